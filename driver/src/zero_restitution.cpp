// SPDX-License-Identifier: MIT
#include "zero_restitution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>

#include "event_search.hpp"
#include "linear_oscillator.hpp"
#include "pdem/error.hpp"

namespace pdem::damper {
namespace {

// Where the mass is: flying, riding the floor or the ceiling, or locked to
// the enclosure for good (no clearance or no mass: the M + m_p oscillator).
enum class Contact { free, floor, ceiling, locked };

// The events are located to this time resolution (s), relative to the start
// of their phase.
constexpr double time_resolution = 1e-13;

// Ten-point Gauss-Legendre rule on [-1, 1]: exact for polynomials of degree
// 19, so on a sixteenth of a drive period the smooth integrands of the base
// work and the dashpot are integrated to round-off.
constexpr double gauss_nodes[5] = {0.1488743389816312, 0.4333953941292472, 0.6794095682990244, 0.8650633666889845,
                                   0.9739065285171717};
constexpr double gauss_weights[5] = {0.2955242247147529, 0.2692667193099963, 0.2190863625159820, 0.1494513491505806,
                                     0.0666713443086881};

// Time is kept as the drive cycle and the offset within it, so that the
// drive's phase w t stays exact however many cycles are run (the drive is
// periodic; only the error messages need the absolute time).
struct State {
  std::int64_t cycle;
  double offset;  // s, in [0, T]
  Contact contact;
  Contact just_left;  // floor or ceiling right after a separation or a non-sticking impact there; else free
  double z, v;        // enclosure floor height and velocity
  double x, u;        // the mass's height and velocity
};

// The strobe (Poincare section) at the end of every drive cycle.
struct Strobe {
  Contact contact;
  double z, v, gap, u;  // gap = x - z
  double stored;        // J
};

class Model {
 public:
  Model(const ZeroRestitutionDevice& d, double f) : d_(d), omega_(2.0 * std::numbers::pi * f), period_(1.0 / f) {
    alone_ = {d.enclosure_mass, d.spring, d.dashpot, d.amplitude, omega_, d.gravity};
    together_ = alone_;
    together_.mass += d.particle_mass;
  }

  // The linear steady state of M + m_p at t = 0, the mass on the floor.
  State initial_state() const {
    const std::complex<double> response = steady_response(together_);
    const double sag = -together_.mass * d_.gravity / d_.spring;
    const bool locked = d_.particle_mass == 0.0 || d_.clearance == 0.0;
    const double z = sag + response.real(), v = -omega_ * response.imag();
    return {0, 0.0, locked ? Contact::locked : Contact::floor, Contact::free, z, v, z, v};
  }

  double stored_energy(const State& s) const {
    const double stretch = s.z - d_.amplitude * std::cos(omega_ * s.offset);
    return 0.5 * d_.enclosure_mass * s.v * s.v + 0.5 * d_.particle_mass * s.u * s.u + 0.5 * d_.spring * stretch * stretch +
           d_.gravity * (d_.enclosure_mass * s.z + d_.particle_mass * s.x);
  }

  // Advances s by one drive cycle, adding the cycle's energies, extremes and
  // impacts into c, and each impact to `impacts` if given.
  void advance(State& s, ZeroRestitutionCycle& c, std::vector<ZeroRestitutionImpact>* impacts) const {
    std::int64_t events = 0;
    while (s.offset < period_) {
      const LinearOscillator motion(s.contact == Contact::free ? alone_ : together_, s.offset, s.z, s.v);
      const double length = period_ - s.offset;
      const std::optional<Event> event = next_event(s, motion, length);
      const double tau = event ? event->tau : length;
      integrate(motion, tau, c);
      const Derivatives z = motion.at(tau);
      const State before = s;
      s.offset = event ? s.offset + tau : period_;
      s.z = z[0], s.v = z[1];
      if (s.contact == Contact::free) s.x = before.x + before.u * tau - 0.5 * d_.gravity * tau * tau, s.u = before.u - d_.gravity * tau;
      else s.x = s.z + (s.contact == Contact::ceiling ? d_.clearance : 0.0), s.u = s.v;
      if (event) apply(*event, s, c, impacts);
      else s.just_left = Contact::free;  // a phase cut by the cycle's end does not start in contact
      if (++events > 100000) {
        std::ostringstream m;
        m << "zero-restitution model: more than 100000 impacts and separations within one drive cycle near t = "
          << (static_cast<double>(s.cycle) + s.offset / period_) * period_
          << " s (the events accumulate; the model cannot continue)";
        throw Error(ErrorKind::unstable, m.str());
      }
    }
    s.offset = 0.0;
    ++s.cycle;
  }

  Strobe strobe(const State& s) const { return {s.contact, s.z, s.v, s.x - s.z, s.u, stored_energy(s)}; }
  double omega() const { return omega_; }

 private:
  enum class EventKind { floor_impact, ceiling_impact, separation };
  struct Event {
    double tau;
    EventKind kind;
  };

  // F = K (z - z_b) + C (z' - z_b') and its first three derivatives: minus the
  // suspension's force on the enclosure.
  GapSample suspension_force(const LinearOscillator& motion, double tau) const {
    const Derivatives z = motion.at(tau), b = motion.base_at(tau);
    GapSample f{};
    double* out[4] = {&f.value, &f.first, &f.second, &f.third};
    for (int k = 0; k < 4; ++k) *out[k] = d_.spring * (z[k] - b[k]) + d_.dashpot * (z[k + 1] - b[k + 1]);
    return f;
  }

  std::optional<Event> next_event(const State& s, const LinearOscillator& motion, double length) const {
    const double chunk = period_ / 64.0;
    switch (s.contact) {
      case Contact::locked: return std::nullopt;
      case Contact::floor:
      case Contact::ceiling: {
        // Riding the floor the contact holds while F <= 0; the ceiling while F >= 0.
        const double sign = s.contact == Contact::floor ? -1.0 : 1.0;
        const GapBounds bounds{d_.spring * motion.derivative_bound(2, 1.0) + d_.dashpot * motion.derivative_bound(3, 1.0),
                               d_.spring * motion.derivative_bound(4, 1.0) + d_.dashpot * motion.derivative_bound(5, 1.0),
                               false};
        auto gap = [&](double tau) {
          const GapSample f = suspension_force(motion, tau);
          return GapSample{sign * f.value, sign * f.first, sign * f.second, sign * f.third};
        };
        if (auto tau = first_zero(gap, bounds, length, chunk, time_resolution)) return Event{*tau, EventKind::separation};
        return std::nullopt;
      }
      case Contact::free: break;
    }
    // Flying: the gap to the floor s = x - z, and to the ceiling G - s.
    const GapBounds floor_bounds{d_.gravity + motion.derivative_bound(2, 0.0), motion.derivative_bound(4, 0.0),
                                 s.just_left == Contact::floor};
    GapBounds ceiling_bounds = floor_bounds;
    ceiling_bounds.starts_in_contact = s.just_left == Contact::ceiling;
    auto floor_gap = [&](double tau) {
      const Derivatives z = motion.at(tau);
      return GapSample{s.x + s.u * tau - 0.5 * d_.gravity * tau * tau - z[0], s.u - d_.gravity * tau - z[1],
                       -d_.gravity - z[2], -z[3]};
    };
    auto ceiling_gap = [&](double tau) {
      const GapSample g = floor_gap(tau);
      return GapSample{d_.clearance - g.value, -g.first, -g.second, -g.third};
    };
    const auto floor = first_zero(floor_gap, floor_bounds, length, chunk, time_resolution);
    const auto ceiling = first_zero(ceiling_gap, ceiling_bounds, floor ? *floor : length, chunk, time_resolution);
    if (ceiling) return Event{*ceiling, EventKind::ceiling_impact};
    if (floor) return Event{*floor, EventKind::floor_impact};
    return std::nullopt;
  }

  void apply(const Event& e, State& s, ZeroRestitutionCycle& c, std::vector<ZeroRestitutionImpact>* impacts) const {
    if (e.kind == EventKind::separation) {
      s.just_left = s.contact;
      s.contact = Contact::free;
      return;
    }
    // A perfectly plastic impact: momentum conserved, relative velocity zero.
    const double M = d_.enclosure_mass, m = d_.particle_mass;
    const double common = (M * s.v + m * s.u) / (M + m);
    const bool at_floor = e.kind == EventKind::floor_impact;
    if (impacts)
      impacts->push_back({(static_cast<double>(s.cycle) + s.offset / period_) * period_, !at_floor,
                          s.x - s.z - (at_floor ? 0.0 : d_.clearance), s.v, s.u, common});
    c.impact_loss += 0.5 * M * m / (M + m) * (s.u - s.v) * (s.u - s.v);
    s.v = s.u = common;
    s.x = s.z + (at_floor ? 0.0 : d_.clearance);
    (at_floor ? c.impacts_floor : c.impacts_ceiling) += 1;
    // The mass rides on if the contact force is compressive at once, else
    // it leaves again with zero relative velocity.
    const double force = d_.spring * (s.z - d_.amplitude * std::cos(omega_ * s.offset)) +
                         d_.dashpot * (s.v + d_.amplitude * omega_ * std::sin(omega_ * s.offset));
    const bool rides = at_floor ? force <= 0.0 : force >= 0.0;
    s.contact = rides ? (at_floor ? Contact::floor : Contact::ceiling) : Contact::free;
    s.just_left = rides ? Contact::free : (at_floor ? Contact::floor : Contact::ceiling);
  }

  // Base work, dashpot dissipation and the extremes of z over [0, length].
  void integrate(const LinearOscillator& motion, double length, ZeroRestitutionCycle& c) const {
    const auto pieces = static_cast<int>(std::ceil(length / (period_ / 16.0)));
    const Derivatives start = motion.at(0.0);
    c.z_min = std::min(c.z_min, start[0]), c.z_max = std::max(c.z_max, start[0]);
    double velocity_left = start[1];
    for (int p = 0; p < pieces; ++p) {
      const double a = length * p / pieces, b = length * (p + 1) / pieces;
      const double half = 0.5 * (b - a), middle = 0.5 * (a + b);
      for (int k = 0; k < 10; ++k) {
        const double tau = middle + (k < 5 ? -1.0 : 1.0) * half * gauss_nodes[k % 5];
        const Derivatives z = motion.at(tau), base = motion.base_at(tau);
        const double relative = z[1] - base[1];
        const double force = d_.spring * (z[0] - base[0]) + d_.dashpot * relative;
        const double w = half * gauss_weights[k % 5];
        c.base_work += -w * force * base[1];
        c.dashpot += w * d_.dashpot * relative * relative;
      }
      const Derivatives end = motion.at(b);
      c.z_min = std::min(c.z_min, end[0]), c.z_max = std::max(c.z_max, end[0]);
      if ((velocity_left > 0.0) != (end[1] > 0.0)) {  // an extremum of z inside: bisect z' = 0
        double lo = a, hi = b;
        for (int k = 0; k < 60 && hi - lo > time_resolution; ++k) {
          const double mid = 0.5 * (lo + hi);
          ((motion.at(mid)[1] > 0.0) == (velocity_left > 0.0) ? lo : hi) = mid;
        }
        const double z = motion.at(0.5 * (lo + hi))[0];
        c.z_min = std::min(c.z_min, z), c.z_max = std::max(c.z_max, z);
      }
      velocity_left = end[1];
    }
  }

  ZeroRestitutionDevice d_;
  double omega_, period_;
  OscillatorParameters alone_, together_;
};

void check_device(const ZeroRestitutionDevice& d, double f) {
  auto require = [](bool ok, const std::string& what) {
    if (!ok) throw Error(ErrorKind::invalid_argument, "zero-restitution model: " + what);
  };
  require(std::isfinite(f) && f > 0.0, "the drive frequency must be finite and > 0 Hz");
  require(std::isfinite(d.enclosure_mass) && d.enclosure_mass > 0.0, "the enclosure mass M must be finite and > 0 kg");
  require(std::isfinite(d.spring) && d.spring > 0.0, "the spring constant K must be finite and > 0 N/m");
  require(std::isfinite(d.dashpot) && d.dashpot > 0.0,
          "the dashpot constant C must be finite and > 0 N s/m (the transient must decay)");
  require(std::isfinite(d.amplitude) && d.amplitude >= 0.0, "the base amplitude A must be finite and >= 0 m");
  require(std::isfinite(d.gravity) && d.gravity >= 0.0, "gravity must be finite and >= 0 m/s^2");
  require(std::isfinite(d.particle_mass) && d.particle_mass >= 0.0, "the particle mass m_p must be finite and >= 0 kg");
  require(std::isfinite(d.clearance) && d.clearance >= 0.0, "the clearance G must be finite and >= 0 m");
}

// The smallest p (in drive cycles) for which the strobe repeats over the
// whole window, within a millionth of the response's scale; 0 if none.
int detect_period(const std::vector<Strobe>& strobes, int longest, double length_scale, double omega) {
  const double position_tolerance = 1e-6 * length_scale, velocity_tolerance = position_tolerance * omega;
  const auto n = static_cast<int>(strobes.size());
  for (int p = 1; p <= longest && 2 * p < n; ++p) {
    bool repeats = true;
    for (int k = 0; k + p < n && repeats; ++k) {
      const Strobe& a = strobes[k];
      const Strobe& b = strobes[k + p];
      repeats = a.contact == b.contact && std::fabs(a.z - b.z) <= position_tolerance &&
                std::fabs(a.gap - b.gap) <= position_tolerance && std::fabs(a.v - b.v) <= velocity_tolerance &&
                std::fabs(a.u - b.u) <= velocity_tolerance;
    }
    if (repeats) return p;
  }
  return 0;
}


// Whether the last p strobes repeat the p before them within `tolerance`
// of the length scale (velocities: times omega): the motion has closed a
// period-p orbit.
bool closes_period(const std::vector<Strobe>& strobes, int p, double length_scale, double omega, double tolerance) {
  const auto n = static_cast<int>(strobes.size());
  if (2 * p > n) return false;
  const double position_tolerance = tolerance * length_scale, velocity_tolerance = position_tolerance * omega;
  for (int k = n - p; k < n; ++k) {
    const Strobe& a = strobes[k - p];
    const Strobe& b = strobes[k];
    if (a.contact != b.contact || std::fabs(a.z - b.z) > position_tolerance ||
        std::fabs(a.gap - b.gap) > position_tolerance || std::fabs(a.v - b.v) > velocity_tolerance ||
        std::fabs(a.u - b.u) > velocity_tolerance)
      return false;
  }
  return true;
}

// The automatic transient, judged from the motion: cycles are run until
// the strobe at each cycle's end closes a period of at most `longest`
// cycles to 1e-10 of the response's scale (the approach to a periodic
// orbit is geometric, so what is left is of that order), or, for a motion
// that never repeats, for 100 free decay times 2M/C and at least 2000
// cycles, at most 1e5. Returns the cycles run; `s` is left at their end.
std::int64_t run_automatic_transient(const Model& model, State& s, const ZeroRestitutionDevice& device, double f,
                                     int longest) {
  const double decay_cycles = 2.0 * device.enclosure_mass / device.dashpot * f;
  const auto limit = static_cast<std::int64_t>(std::clamp(std::ceil(100.0 * decay_cycles), 2000.0, 1e5));
  std::vector<Strobe> strobes{model.strobe(s)};
  double scale = std::max(device.amplitude, device.clearance);
  for (std::int64_t n = 1; n <= limit; ++n) {
    ZeroRestitutionCycle c{s.z, s.z, 0.0, 0.0, 0.0, 0, 0};
    model.advance(s, c, nullptr);
    scale = std::max(scale, 0.5 * (c.z_max - c.z_min));
    strobes.push_back(model.strobe(s));
    // Only the last 2 `longest` strobes are compared.
    if (strobes.size() > static_cast<std::size_t>(4 * longest))
      strobes.erase(strobes.begin(), strobes.end() - 2 * longest);
    for (int p = 1; p <= longest; ++p)
      if (closes_period(strobes, p, scale, model.omega(), 1e-10)) return n;
  }
  return limit;
}
}  // namespace

ZeroRestitutionPoint solve_zero_restitution(const ZeroRestitutionDevice& device, double f,
                                            const ZeroRestitutionSettings& settings) {
  check_device(device, f);
  if (settings.measured_cycles < 1 || settings.measured_cycles > 10000000 || settings.transient_cycles < 0 ||
      settings.transient_cycles > 10000000 || settings.longest_period < 1)
    throw Error(ErrorKind::invalid_argument,
                "zero-restitution model: measured cycles must be in [1, 1e7], transient cycles in [0, 1e7] (0: "
                "automatic), the longest period >= 1");
  const Model model(device, f);
  ZeroRestitutionPoint r;
  r.f = f;
  State s = model.initial_state();
  r.transient_cycles = settings.transient_cycles > 0
                           ? settings.transient_cycles
                           : run_automatic_transient(model, s, device, f, settings.longest_period);
  // A given transient is run here; the automatic one has been.
  const std::int64_t start = settings.transient_cycles > 0 ? 0 : r.transient_cycles;
  const std::int64_t total = r.transient_cycles + settings.measured_cycles;
  std::vector<Strobe> strobes;
  strobes.reserve(static_cast<std::size_t>(settings.measured_cycles) + 1);
  r.per_cycle.reserve(static_cast<std::size_t>(settings.measured_cycles));
  for (std::int64_t n = start; n < total; ++n) {
    if (n == r.transient_cycles) strobes.push_back(model.strobe(s));
    ZeroRestitutionCycle c{s.z, s.z, 0.0, 0.0, 0.0, 0, 0};
    model.advance(s, c, settings.record_impacts && n >= r.transient_cycles ? &r.impacts : nullptr);
    if (n >= r.transient_cycles) {
      r.per_cycle.push_back(c);
      strobes.push_back(model.strobe(s));
    }
  }

  r.end_z = s.z, r.end_v = s.v, r.end_gap = s.x - s.z, r.end_u = s.u;
  double scale = std::max(device.amplitude, device.clearance);
  for (const auto& c : r.per_cycle) scale = std::max(scale, 0.5 * (c.z_max - c.z_min));
  r.period = detect_period(strobes, settings.longest_period, scale, model.omega());
  // A periodic response is measured over a whole number of its periods.
  const auto measured = static_cast<std::int64_t>(r.per_cycle.size());
  r.cycles = r.period > 0 ? measured / r.period * r.period : measured;
  r.per_cycle.resize(static_cast<std::size_t>(r.cycles));
  double z_min = std::numeric_limits<double>::infinity(), z_max = -z_min, half_ranges = 0;
  double impacts_floor = 0, impacts_ceiling = 0;
  for (const auto& c : r.per_cycle) {
    z_min = std::min(z_min, c.z_min), z_max = std::max(z_max, c.z_max);
    half_ranges += 0.5 * (c.z_max - c.z_min);
    r.W_base += c.base_work, r.E_dashpot += c.dashpot, r.E_imp += c.impact_loss;
    impacts_floor += static_cast<double>(c.impacts_floor), impacts_ceiling += static_cast<double>(c.impacts_ceiling);
  }
  const double stored_change = strobes[static_cast<std::size_t>(r.cycles)].stored - strobes.front().stored;
  r.energy_residual = stored_change - (r.W_base - r.E_dashpot - r.E_imp);
  const double cycles = static_cast<double>(r.cycles);
  r.z_amp = 0.5 * (z_max - z_min);
  r.z_amp_cycle_mean = half_ranges / cycles;
  r.W_base /= cycles, r.E_dashpot /= cycles, r.E_imp /= cycles;
  r.stored_change = stored_change / cycles;
  r.impacts_floor = impacts_floor / cycles, r.impacts_ceiling = impacts_ceiling / cycles;
  return r;
}

}  // namespace pdem::damper
