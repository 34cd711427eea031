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

namespace {

// Sums over grains of each ledger channel's force (and torque) dotted with
// three vectors of the grain: dx/dt = v(t+dt) - dt/2 a(t+dt) of the step just
// made (back), and v and a at the new time (for the next step).
struct ChannelSums {
  ChannelWork back, velocity, acceleration;
};

ChannelWork add(const ChannelWork& a, const ChannelWork& b) {
  return {a.collision_grain + b.collision_grain, a.friction_grain + b.friction_grain,
          a.collision_wall + b.collision_wall, a.friction_wall + b.friction_wall};
}

// With Kick, v(t+dt) = predicted + dt/2 (a(t+dt) - a(t)) and the same for spin
// first; with Ledger, the channel sums at the (new) state.
template <bool Rotation, bool Ledger, bool Kick>
ChannelSums advance(ParticleArrays& p, double dt, double gravity, int threads) {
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
  // Raw pointers, so that the compiler knows the stores to v do not move them.
  const Channels c(p.channels);
  auto range = [&](std::int64_t first, std::int64_t last) {
    double back_cg = 0, back_fg = 0, back_cw = 0, back_fw = 0;
    double vel_cg = 0, vel_fg = 0, vel_cw = 0, vel_fw = 0;
    double acc_cg = 0, acc_fg = 0, acc_cw = 0, acc_fw = 0;
#pragma omp simd reduction(+ : back_cg, back_fg, back_cw, back_fw, vel_cg, vel_fg, vel_cw, vel_fw, acc_cg, acc_fg, \
                               acc_cw, acc_fw)
    for (std::int64_t i = first; i < last; ++i) {
      const double kick_scale = half_dt * inv_mass[i];
      if constexpr (Kick) {
        vx[i] += kick_scale * (fx[i] - gx[i]);
        vy[i] += kick_scale * (fy[i] - gy[i]);
        vz[i] += kick_scale * (fz[i] - gz[i]);
      }
      if constexpr (Ledger) {
        const double ax = fx[i] * inv_mass[i], ay = fy[i] * inv_mass[i], az = fz[i] * inv_mass[i] - gravity;
        const double ux = vx[i] - half_dt * ax, uy = vy[i] - half_dt * ay, uz = vz[i] - half_dt * az;
        auto channel = [&](const double* __restrict x, const double* __restrict y, const double* __restrict z,
                           double& back, double& velocity, double& acceleration) {
          back += x[i] * ux + y[i] * uy + z[i] * uz;
          velocity += x[i] * vx[i] + y[i] * vy[i] + z[i] * vz[i];
          acceleration += x[i] * ax + y[i] * ay + z[i] * az;
        };
        channel(c.cg_x, c.cg_y, c.cg_z, back_cg, vel_cg, acc_cg);
        channel(c.cw_x, c.cw_y, c.cw_z, back_cw, vel_cw, acc_cw);
        if constexpr (Rotation) {
          channel(c.fg_x, c.fg_y, c.fg_z, back_fg, vel_fg, acc_fg);
          channel(c.fw_x, c.fw_y, c.fw_z, back_fw, vel_fw, acc_fw);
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
#pragma omp simd reduction(+ : back_fg, back_fw, vel_fg, vel_fw, acc_fg, acc_fw)
      for (std::int64_t i = first; i < last; ++i) {
        if constexpr (Kick) {
          const double spin_scale = half_dt * inv_inertia[i];
          wx[i] += spin_scale * (tx[i] - sx[i]);
          wy[i] += spin_scale * (ty[i] - sy[i]);
          wz[i] += spin_scale * (tz[i] - sz[i]);
        }
        if constexpr (Ledger) {
          // Spin part of the frictional work; the walls exert every torque that grain contacts do not.
          const double bx = tx[i] * inv_inertia[i], by = ty[i] * inv_inertia[i], bz = tz[i] * inv_inertia[i];
          const double ox = wx[i] - half_dt * bx, oy = wy[i] - half_dt * by, oz = wz[i] - half_dt * bz;
          const double grain_x = c.tg_x[i], grain_y = c.tg_y[i], grain_z = c.tg_z[i];
          const double wall_x = tx[i] - grain_x, wall_y = ty[i] - grain_y, wall_z = tz[i] - grain_z;
          back_fg += grain_x * ox + grain_y * oy + grain_z * oz;
          vel_fg += grain_x * wx[i] + grain_y * wy[i] + grain_z * wz[i];
          acc_fg += grain_x * bx + grain_y * by + grain_z * bz;
          back_fw += wall_x * ox + wall_y * oy + wall_z * oz;
          vel_fw += wall_x * wx[i] + wall_y * wy[i] + wall_z * wz[i];
          acc_fw += wall_x * bx + wall_y * by + wall_z * bz;
        }
      }
    }
    return ChannelSums{{back_cg, back_fg, back_cw, back_fw}, {vel_cg, vel_fg, vel_cw, vel_fw},
                       {acc_cg, acc_fg, acc_cw, acc_fw}};
  };
  return over_grain_ranges<ChannelSums>(n, threads, range, [](const ChannelSums& a, const ChannelSums& b) {
    return ChannelSums{add(a.back, b.back), add(a.velocity, b.velocity), add(a.acceleration, b.acceleration)};
  });
}

}  // namespace

template <bool Rotation, bool Ledger>
ChannelWork kick(ParticleArrays& p, double dt, double gravity, int threads, PendingWork& pending) {
  const ChannelSums sums = advance<Rotation, Ledger, true>(p, dt, gravity, threads);
  if constexpr (!Ledger) return ChannelWork{};
  // The work of a channel over the step: the trapezoid of its force along the
  // displacement, W = (F(t) + F(t+dt))/2 . dx, dx = dt (v(t) + dt/2 a(t)). The
  // F(t) half was prepared at the end of the previous step as F . v and F . a.
  const double half_dt = 0.5 * dt;
  auto work = [&](double back, double velocity, double acceleration) {
    return half_dt * (back + velocity + half_dt * acceleration);
  };
  const ChannelWork done{
      work(sums.back.collision_grain, pending.velocity.collision_grain, pending.acceleration.collision_grain),
      work(sums.back.friction_grain, pending.velocity.friction_grain, pending.acceleration.friction_grain),
      work(sums.back.collision_wall, pending.velocity.collision_wall, pending.acceleration.collision_wall),
      work(sums.back.friction_wall, pending.velocity.friction_wall, pending.acceleration.friction_wall)};
  pending = {sums.velocity, sums.acceleration};
  return done;
}

template <bool Rotation>
PendingWork pending_work(ParticleArrays& p, double gravity, int threads) {
  const ChannelSums sums = advance<Rotation, true, false>(p, 0.0, gravity, threads);
  return {sums.velocity, sums.acceleration};
}

template DriftReport drift<true>(ParticleArrays&, double, double, const BoxGeometry&, double, const NeighborList&, int);
template DriftReport drift<false>(ParticleArrays&, double, double, const BoxGeometry&, double, const NeighborList&,
                                  int);
template ChannelWork kick<true, true>(ParticleArrays&, double, double, int, PendingWork&);
template ChannelWork kick<true, false>(ParticleArrays&, double, double, int, PendingWork&);
template ChannelWork kick<false, true>(ParticleArrays&, double, double, int, PendingWork&);
template ChannelWork kick<false, false>(ParticleArrays&, double, double, int, PendingWork&);
template PendingWork pending_work<true>(ParticleArrays&, double, int);
template PendingWork pending_work<false>(ParticleArrays&, double, int);

}  // namespace pdem
