#include "integrator.hpp"

#include <algorithm>

#include "threading.hpp"

namespace pdem {
namespace {

struct Channels {
  const double* __restrict cg_x;
  const double* __restrict cg_y;
  const double* __restrict cg_z;
  const double* __restrict fg_x;
  const double* __restrict fg_y;
  const double* __restrict fg_z;
  const double* __restrict tg_x;
  const double* __restrict tg_y;
  const double* __restrict tg_z;
  const double* __restrict cw_x;
  const double* __restrict cw_y;
  const double* __restrict cw_z;
  const double* __restrict fw_x;
  const double* __restrict fw_y;
  const double* __restrict fw_z;
  explicit Channels(const LedgerChannels& c)
      : cg_x(c.collision_grain_x.data()),
        cg_y(c.collision_grain_y.data()),
        cg_z(c.collision_grain_z.data()),
        fg_x(c.friction_grain_x.data()),
        fg_y(c.friction_grain_y.data()),
        fg_z(c.friction_grain_z.data()),
        tg_x(c.friction_torque_grain_x.data()),
        tg_y(c.friction_torque_grain_y.data()),
        tg_z(c.friction_torque_grain_z.data()),
        cw_x(c.collision_wall_x.data()),
        cw_y(c.collision_wall_y.data()),
        cw_z(c.collision_wall_z.data()),
        fw_x(c.friction_wall_x.data()),
        fw_y(c.friction_wall_y.data()),
        fw_z(c.friction_wall_z.data()) {}
};

}  // namespace

template <bool Rotation>
DriftReport drift(ParticleArrays& p, double dt, double gravity, const BoxGeometry& box, double floor_z_end,
                  const NeighborList& neighbors, int threads) {
  const auto n = static_cast<std::int64_t>(p.size());
  double* __restrict x = p.x.data();
  double* __restrict y = p.y.data();
  double* __restrict z = p.z.data();
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict inv_mass = p.inv_mass.data();
  const double* __restrict x0 = neighbors.reference_x();
  const double* __restrict y0 = neighbors.reference_y();
  const double* __restrict z0 = neighbors.reference_z();
  const double half_dt = 0.5 * dt;
  struct Moved {
    double largest;
    std::int64_t outside;
  };
  auto range = [&](std::int64_t first, std::int64_t last) {
    double largest = 0.0;
    std::int64_t outside = 0;
#pragma omp simd reduction(max : largest) reduction(+ : outside)
    for (std::int64_t i = first; i < last; ++i) {
      const double ax = fx[i] * inv_mass[i], ay = fy[i] * inv_mass[i], az = fz[i] * inv_mass[i] - gravity;
      x[i] += dt * (vx[i] + half_dt * ax);
      y[i] += dt * (vy[i] + half_dt * ay);
      z[i] += dt * (vz[i] + half_dt * az);
      vx[i] += dt * ax, vy[i] += dt * ay, vz[i] += dt * az;
      const double zb = z[i] - floor_z_end;
      const double dx = x[i] - x0[i], dy = y[i] - y0[i], dz = zb - z0[i];
      largest = std::max(largest, dx * dx + dy * dy + dz * dz);
      // Written so that a NaN coordinate counts as outside.
      const bool inside =
          x[i] >= 0.0 && x[i] <= box.length_x && y[i] >= 0.0 && y[i] <= box.length_y && zb >= 0.0 && zb <= box.height;
      outside += inside ? 0 : 1;
    }
    if constexpr (Rotation) {
      double* __restrict wx = p.wx.data();
      double* __restrict wy = p.wy.data();
      double* __restrict wz = p.wz.data();
      const double* __restrict tx = p.tx.data();
      const double* __restrict ty = p.ty.data();
      const double* __restrict tz = p.tz.data();
      const double* __restrict inv_inertia = p.inv_inertia.data();
#pragma omp simd
      for (std::int64_t i = first; i < last; ++i) {
        wx[i] += dt * tx[i] * inv_inertia[i];
        wy[i] += dt * ty[i] * inv_inertia[i];
        wz[i] += dt * tz[i] * inv_inertia[i];
      }
    }
    return Moved{largest, outside};
  };
  const Moved moved = over_grain_ranges<Moved>(n, threads, range, [](Moved a, Moved b) {
    return Moved{std::max(a.largest, b.largest), a.outside + b.outside};
  });
  DriftReport report{moved.largest, -1};
  if (moved.outside > 0) {
    for (std::int64_t i = 0; i < n; ++i) {
      const double zb = z[i] - floor_z_end;
      if (!(x[i] >= 0.0 && x[i] <= box.length_x && y[i] >= 0.0 && y[i] <= box.length_y && zb >= 0.0 &&
            zb <= box.height)) {
        report.first_outside = i;
        break;
      }
    }
  }
  return report;
}

template <bool Rotation, bool Ledger>
ChannelWork kick(ParticleArrays& p, double dt, double gravity, int threads) {
  const auto n = static_cast<std::int64_t>(p.size());
  double* __restrict vx = p.vx.data();
  double* __restrict vy = p.vy.data();
  double* __restrict vz = p.vz.data();
  const double* __restrict fx = p.fx.data();
  const double* __restrict fy = p.fy.data();
  const double* __restrict fz = p.fz.data();
  const double* __restrict gx = p.fx_prev.data();
  const double* __restrict gy = p.fy_prev.data();
  const double* __restrict gz = p.fz_prev.data();
  const double* __restrict inv_mass = p.inv_mass.data();
  const double half_dt = 0.5 * dt;
  auto range = [&](std::int64_t first, std::int64_t last) {
    double collision_grain = 0, friction_grain = 0, collision_wall = 0, friction_wall = 0;
    // The ledger books each channel's force as the trapezoid along the step's
    // displacement, dx = dt (v(t+dt) - dt/2 a(t+dt)): over a velocity-Verlet step
    // the channels then add up to the kinetic-energy change up to a term
    // m dt^2/8 (a(t+dt)^2 - a(t)^2) that telescopes over the run, so the residual
    // is the integrator's error in the elastic energy alone.
    // Raw pointers, so that the compiler knows the stores to v do not move them.
    const Channels now(p.channels), before(p.channels_prev);
#pragma omp simd reduction(+ : collision_grain, friction_grain, collision_wall, friction_wall)
    for (std::int64_t i = first; i < last; ++i) {
      const double kick_scale = half_dt * inv_mass[i];
      vx[i] += kick_scale * (fx[i] - gx[i]);
      vy[i] += kick_scale * (fy[i] - gy[i]);
      vz[i] += kick_scale * (fz[i] - gz[i]);
      if constexpr (Ledger) {
        const double ux = vx[i] - kick_scale * fx[i];
        const double uy = vy[i] - kick_scale * fy[i];
        const double uz = vz[i] - kick_scale * fz[i] + half_dt * gravity;
        collision_grain += (now.cg_x[i] + before.cg_x[i]) * ux + (now.cg_y[i] + before.cg_y[i]) * uy +
                           (now.cg_z[i] + before.cg_z[i]) * uz;
        collision_wall += (now.cw_x[i] + before.cw_x[i]) * ux + (now.cw_y[i] + before.cw_y[i]) * uy +
                          (now.cw_z[i] + before.cw_z[i]) * uz;
        if constexpr (Rotation) {
          friction_grain += (now.fg_x[i] + before.fg_x[i]) * ux + (now.fg_y[i] + before.fg_y[i]) * uy +
                            (now.fg_z[i] + before.fg_z[i]) * uz;
          friction_wall += (now.fw_x[i] + before.fw_x[i]) * ux + (now.fw_y[i] + before.fw_y[i]) * uy +
                           (now.fw_z[i] + before.fw_z[i]) * uz;
        }
      }
    }
    if constexpr (Rotation) {
      double* __restrict wx = p.wx.data();
      double* __restrict wy = p.wy.data();
      double* __restrict wz = p.wz.data();
      const double* __restrict tx = p.tx.data();
      const double* __restrict ty = p.ty.data();
      const double* __restrict tz = p.tz.data();
      const double* __restrict sx = p.tx_prev.data();
      const double* __restrict sy = p.ty_prev.data();
      const double* __restrict sz = p.tz_prev.data();
      const double* __restrict inv_inertia = p.inv_inertia.data();
#pragma omp simd reduction(+ : friction_grain, friction_wall)
      for (std::int64_t i = first; i < last; ++i) {
        const double spin_scale = half_dt * inv_inertia[i];
        wx[i] += spin_scale * (tx[i] - sx[i]);
        wy[i] += spin_scale * (ty[i] - sy[i]);
        wz[i] += spin_scale * (tz[i] - sz[i]);
        if constexpr (Ledger) {
          // Spin part of the frictional work; the walls exert every torque that grain contacts do not.
          const double ox = wx[i] - spin_scale * tx[i], oy = wy[i] - spin_scale * ty[i],
                       oz = wz[i] - spin_scale * tz[i];
          const double grain_x = now.tg_x[i] + before.tg_x[i];
          const double grain_y = now.tg_y[i] + before.tg_y[i];
          const double grain_z = now.tg_z[i] + before.tg_z[i];
          friction_grain += grain_x * ox + grain_y * oy + grain_z * oz;
          friction_wall +=
              (tx[i] + sx[i] - grain_x) * ox + (ty[i] + sy[i] - grain_y) * oy + (tz[i] + sz[i] - grain_z) * oz;
        }
      }
    }
    return ChannelWork{collision_grain, friction_grain, collision_wall, friction_wall};
  };
  const ChannelWork sums = over_grain_ranges<ChannelWork>(n, threads, range, [](ChannelWork a, ChannelWork b) {
    return ChannelWork{a.collision_grain + b.collision_grain, a.friction_grain + b.friction_grain,
                       a.collision_wall + b.collision_wall, a.friction_wall + b.friction_wall};
  });
  return ChannelWork{half_dt * sums.collision_grain, half_dt * sums.friction_grain, half_dt * sums.collision_wall,
                     half_dt * sums.friction_wall};
}

template DriftReport drift<true>(ParticleArrays&, double, double, const BoxGeometry&, double, const NeighborList&, int);
template DriftReport drift<false>(ParticleArrays&, double, double, const BoxGeometry&, double, const NeighborList&,
                                  int);
template ChannelWork kick<true, true>(ParticleArrays&, double, double, int);
template ChannelWork kick<true, false>(ParticleArrays&, double, double, int);
template ChannelWork kick<false, true>(ParticleArrays&, double, double, int);
template ChannelWork kick<false, false>(ParticleArrays&, double, double, int);

}  // namespace pdem
