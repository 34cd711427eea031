// SPDX-License-Identifier: MIT
// Walls as planes and periodic boundaries (boundaries.hpp): the contacts and
// elastic forces against an all-pairs, all-images search written here; the
// vector kernels against the scalar one with the full law; and the ledger
// with walls that move on their own.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "pdem/instruction_set.hpp"
#include "pdem/system.hpp"

namespace {

using pdem::InstructionSet;
using pdem::Vec3;

double norm(const Vec3<double>& v) { return std::sqrt(dot(v, v)); }

struct Scene {
  std::string name;
  pdem::SystemConfig config;
  std::vector<pdem::ParticleState> grains;
};

// The separation r_i - r_j at its nearest image, searched over the images
// m L, m = -1, 0, 1, along each periodic axis (grains lie within a period of
// each other's image, so these suffice).
Vec3<double> nearest_separation(const Vec3<double>& d, const pdem::Periodicity& periods) {
  Vec3<double> best = d;
  for (int mx = -1; mx <= 1; ++mx)
    for (int my = -1; my <= 1; ++my)
      for (int mz = -1; mz <= 1; ++mz) {
        if ((mx && !periods[0].periodic()) || (my && !periods[1].periodic()) || (mz && !periods[2].periodic())) continue;
        const Vec3<double> image{d.x + mx * periods[0].length, d.y + my * periods[1].length, d.z + mz * periods[2].length};
        if (dot(image, image) < dot(best, best)) best = image;
      }
  return best;
}

// The signed distance of a point in front of wall w at time t, frame at rest.
double wall_distance(const pdem::WallPlane& wall, const Vec3<double>& r, double t) {
  const Vec3<double> n = (1.0 / norm(wall.normal)) * wall.normal;
  return dot(n, r - (wall.point + t * wall.velocity));
}

// Grains of radii in [0.8, 1] x 1 mm, each but the first placed touching an
// earlier one (overlap 0.3 % of the sum of radii) in a random direction, or
// one try in four touching a wall (overlap 0.5 % of its radius) at the foot
// of an earlier grain; kept where it overlaps no other grain by more than
// 0.31 % and no wall by more than 1 % of its radius, inside `low`..`high`
// (wrapped along periodic axes).
std::vector<pdem::ParticleState> touching_grains(const pdem::SystemConfig& config, int count, Vec3<double> low,
                                                 Vec3<double> high, unsigned seed) {
  std::mt19937_64 draw(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<pdem::ParticleState> grains;
  for (int tries = 0; static_cast<int>(grains.size()) < count && tries < 200000; ++tries) {
    pdem::ParticleState p;
    p.radius = 1e-3 * (0.8 + 0.2 * uniform(draw));
    p.mass = 7850.0 * 4.0 / 3.0 * std::numbers::pi * p.radius * p.radius * p.radius;
    if (grains.empty()) {
      p.position = {low.x + (high.x - low.x) * uniform(draw), low.y + (high.y - low.y) * uniform(draw),
                    low.z + (high.z - low.z) * uniform(draw)};
    } else if (tries % 4 == 0 && !config.walls.empty()) {
      const pdem::WallPlane& wall = config.walls[draw() % config.walls.size()];
      const Vec3<double> n = (1.0 / norm(wall.normal)) * wall.normal;
      const Vec3<double> q = grains[draw() % grains.size()].position;
      p.position = q - (wall_distance(wall, q, 0.0) - 0.995 * p.radius) * n;
    } else {
      const pdem::ParticleState& other = grains[draw() % grains.size()];
      Vec3<double> direction{gauss(draw), gauss(draw), gauss(draw)};
      direction = (1.0 / norm(direction)) * direction;
      p.position = other.position + (0.997 * (p.radius + other.radius)) * direction;
    }
    double* c[3] = {&p.position.x, &p.position.y, &p.position.z};
    const double lo[3] = {low.x, low.y, low.z}, hi[3] = {high.x, high.y, high.z};
    bool fits = true;
    for (int k = 0; k < 3; ++k) {
      const pdem::PeriodicAxis& axis = config.periodic[k];
      if (axis.periodic())
        *c[k] -= axis.length * std::floor((*c[k] - axis.low) / axis.length);
      else
        fits = fits && *c[k] >= lo[k] && *c[k] <= hi[k];
    }
    for (const pdem::WallPlane& wall : config.walls)
      fits = fits && wall_distance(wall, p.position, 0.0) > 0.99 * p.radius;
    for (const pdem::ParticleState& q : grains) {
      const Vec3<double> d = nearest_separation(p.position - q.position, config.periodic);
      fits = fits && norm(d) > (1.0 - 0.0031) * (p.radius + q.radius);
    }
    if (!fits) continue;
    p.velocity = {0.3 * gauss(draw), 0.3 * gauss(draw), 0.3 * gauss(draw)};
    p.angular_velocity = {300.0 * gauss(draw), 300.0 * gauss(draw), 300.0 * gauss(draw)};
    grains.push_back(p);
  }
  return grains;
}

// Three geometries, each with contacts across what it has:
//  - periodic along x, y and z (no walls, no gravity), 6 mm periods;
//  - periodic along x, a floor and a ceiling tilted about x and sliding along
//    x, and a side wall at y = 0;
//  - a hopper: a floor rising at 0.05 m/s, two walls inclined 30 degrees
//    from the vertical, two at y = 0 and y = 8 mm, one of them sliding.
std::vector<Scene> scenes(const pdem::ContactParameters& law) {
  std::vector<Scene> out;
  {
    Scene s{"periodic x, y, z", {}, {}};
    s.config.walls.clear();
    s.config.gravity = 0.0;
    s.config.periodic = {pdem::PeriodicAxis{0.0, 0.009}, pdem::PeriodicAxis{-0.002, 0.0075},
                         pdem::PeriodicAxis{0.001, 0.0072}};
    s.config.contact = law;
    s.grains = touching_grains(s.config, 120, {0, 0, 0}, {0, 0, 0}, 5);
    out.push_back(s);
  }
  {
    Scene s{"periodic x, tilted and sliding walls", {}, {}};
    const double tilt = 0.2;
    s.config.walls = {{{0.0, std::sin(tilt), std::cos(tilt)}, {0.0, 0.0, 0.0}, {0.02, 0.0, 0.0}, "floor"},
                      {{0.0, 0.0, -1.0}, {0.0, 0.0, 0.008}, {-0.01, 0.0, 0.0}, "ceiling"},
                      {{0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}, {}, "side"},
                      {{0.0, -1.0, 0.0}, {0.0, 0.008, 0.0}, {}, "other side"}};
    s.config.periodic[0] = {0.0, 0.008};
    s.config.contact = law;
    s.grains = touching_grains(s.config, 110, {0, 0.0, -0.002}, {0, 0.008, 0.008}, 6);
    out.push_back(s);
  }
  {
    Scene s{"hopper", {}, {}};
    const double a = std::numbers::pi / 6.0;
    s.config.walls = {{{0.0, 0.0, 1.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.05}, "floor"},
                      {{std::cos(a), 0.0, std::sin(a)}, {0.0, 0.0, 0.0}, {}, "left"},
                      {{-std::cos(a), 0.0, std::sin(a)}, {0.012, 0.0, 0.0}, {}, "right"},
                      {{0.0, 1.0, 0.0}, {0.0, 0.0, 0.0}, {0.0, 0.0, -0.03}, "front"},
                      {{0.0, -1.0, 0.0}, {0.0, 0.008, 0.0}, {}, "back"}};
    s.config.contact = law;
    s.grains = touching_grains(s.config, 110, {-0.01, 0.0, 0.0}, {0.022, 0.008, 0.02}, 7);
    out.push_back(s);
  }
  return out;
}

pdem::System make_system(const Scene& scene, InstructionSet set) {
  pdem::SystemConfig config = scene.config;
  config.instruction_set = set;
  config.max_impact_speed = 30.0;
  pdem::System system(config);
  for (const pdem::ParticleState& g : scene.grains) system.add_particle(g);
  return system;
}

// The set of contacts (grain, other grain or -1, wall or -1) and each
// grain's elastic force, by the all-pairs, all-images search.
using Key = std::tuple<int, int, int>;
struct BruteForce {
  std::set<Key> contacts;
  std::vector<Vec3<double>> force;
  std::vector<Vec3<double>> wall_force;  // on each wall
};

BruteForce brute_force(pdem::System& system) {
  const pdem::SystemConfig& config = system.config();
  const auto n = static_cast<int>(system.size());
  BruteForce b;
  b.force.assign(n, {0.0, 0.0, 0.0});
  b.wall_force.assign(config.walls.size(), {0.0, 0.0, 0.0});
  for (int i = 0; i < n; ++i) {
    const pdem::ParticleState p = system.particle(i);
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      const pdem::ParticleState q = system.particle(j);
      const Vec3<double> d = nearest_separation(p.position - q.position, config.periodic);
      const double overlap = p.radius + q.radius - norm(d);
      if (overlap <= 0.0) continue;
      if (i < j) b.contacts.insert({i, j, -1});
      b.force[i] = b.force[i] + (config.contact.kn * std::pow(overlap, 1.5) / norm(d)) * d;
    }
    for (std::size_t w = 0; w < config.walls.size(); ++w) {
      const pdem::WallPlane& wall = config.walls[w];
      const Vec3<double> point = wall.point + system.wall_frame().displacement;
      const double overlap = p.radius - wall_distance({wall.normal, point, wall.velocity, ""}, p.position, system.time());
      if (overlap <= 0.0) continue;
      b.contacts.insert({i, -1, static_cast<int>(w)});
      const Vec3<double> f = (config.contact.kn * std::pow(overlap, 1.5)) * wall.normal;
      b.force[i] = b.force[i] + f;
      b.wall_force[w] = b.wall_force[w] - f;
    }
  }
  return b;
}

// min_pairs: the grain pairs in contact below which the search is not tested.
void expect_matches_brute_force(pdem::System& system, const std::string& what, int min_pairs) {
  const BruteForce b = brute_force(system);
  std::set<Key> listed;
  for (const pdem::Contact& c : system.contacts()) {
    const bool pair = c.other >= 0;
    listed.insert({pair ? std::min(c.particle, c.other) : c.particle, pair ? std::max(c.particle, c.other) : -1,
                   c.wall});
  }
  EXPECT_EQ(listed, b.contacts) << what;
  int pairs = 0, walls = 0;
  for (const Key& k : b.contacts) (std::get<1>(k) >= 0 ? pairs : walls)++;
  if (!system.config().walls.empty() && min_pairs > 0) {
    EXPECT_GT(walls, 3) << what << ": too few wall contacts";
  }
  EXPECT_GE(pairs, min_pairs) << what << ": too few contacts to test the search";
  double scale = 0.0;
  for (const auto& f : b.force) scale = std::max(scale, norm(f));
  // Sums of a dozen forces in another order, and the vector kernels' square
  // roots (two Newton steps from a 14-bit estimate): 1e-12 of the largest force.
  for (int i = 0; i < static_cast<int>(system.size()); ++i)
    EXPECT_LE(norm(system.contact_force(i) - b.force[i]), 1e-12 * scale) << what << " grain " << i;
  const auto loads = system.wall_loads();
  ASSERT_EQ(loads.size(), b.wall_force.size());
  for (std::size_t w = 0; w < loads.size(); ++w)
    EXPECT_LE(norm(loads[w].force - b.wall_force[w]), 1e-11 * scale) << what << " wall " << w;
  std::printf("%s: %d grain pairs and %d wall contacts in contact\n", what.c_str(), pairs, walls);
}

std::vector<InstructionSet> instruction_sets() {
  std::vector<InstructionSet> sets{InstructionSet::scalar};
  for (InstructionSet set : {InstructionSet::avx2, InstructionSet::avx512})
    if (pdem::instruction_set_supported(set)) sets.push_back(set);
  return sets;
}

// Elastic grains (the law's elastic force alone): every kernel finds the
// contacts and forces of the brute-force search, at the placement (about as
// many pairs in contact as grains) and after 2000 steps of 1 us at 0.3 m/s
// rms, in which the packing expands, grains cross the periods and the list
// is rebuilt (its build wraps them).
TEST(Boundaries, ContactsAndElasticForcesMatchAnAllImagesSearch) {
  pdem::ContactParameters elastic;
  elastic.gamma_n = 0.0, elastic.gamma_t = 0.0;
  for (const Scene& scene : scenes(elastic)) {
    for (InstructionSet set : instruction_sets()) {
      const std::string what = scene.name + ", " + pdem::instruction_set_name(set);
      pdem::System system = make_system(scene, set);
      expect_matches_brute_force(system, what + ", placed", static_cast<int>(system.size()) / 2);
      for (int k = 0; k < 2000; ++k) system.step(1e-6);
      EXPECT_GT(system.neighbor_list_builds(), 1u) << what;
      expect_matches_brute_force(system, what + ", after 2000 steps", 0);
    }
  }
}

// Moving every grain by a third of the period along x (and across it)
// changes no force: the images, not the coordinates, decide.
TEST(Boundaries, APeriodicShiftChangesNoForce) {
  pdem::ContactParameters elastic;
  elastic.gamma_n = 0.0, elastic.gamma_t = 0.0;
  const Scene scene = scenes(elastic)[0];
  Scene shifted = scene;
  for (pdem::ParticleState& g : shifted.grains) g.position.x += scene.config.periodic[0].length / 3.0;
  for (InstructionSet set : instruction_sets()) {
    pdem::System a = make_system(scene, set), b = make_system(shifted, set);
    for (int i = 0; i < static_cast<int>(a.size()); ++i) {
      const double scale = norm(a.contact_force(i)) + 1e-3;
      EXPECT_LT(norm(a.contact_force(i) - b.contact_force(i)), 1e-11 * scale)
          << pdem::instruction_set_name(set) << " grain " << i;
    }
  }
}

// 300 steps of 2e-7 s; the sum over them of each wall's onset impulse
// (WallLoad::onset_impulse), and of their magnitudes.
struct OnsetTotals {
  std::vector<Vec3<double>> per_wall;
  double magnitude = 0.0;
};
OnsetTotals run_300_steps(pdem::System& system) {
  OnsetTotals t;
  t.per_wall.assign(system.wall_loads().size(), {0.0, 0.0, 0.0});
  for (int k = 0; k < 300; ++k) {
    system.step(2e-7);
    for (std::size_t w = 0; w < t.per_wall.size(); ++w) {
      t.per_wall[w] = t.per_wall[w] + system.wall_loads()[w].onset_impulse;
      t.magnitude += norm(system.wall_loads()[w].onset_impulse);
    }
  }
  return t;
}

// The vector kernels against the scalar one, with the paper's law (damping,
// friction, spin), over 300 steps of t_c/35: as tests/test_vector_kernels.cpp,
// round-off amplified by the dense contacts' chaos. (Over many collision
// times the runs part: a dense gas at 0.3 m/s doubles a perturbation every
// few collisions.) The walls' onset impulses too, which reach the ledger
// only through moving walls and which a host integrating a wall applies.
TEST(Boundaries, VectorKernelsAgreeWithTheScalarKernel) {
  double onsets_seen = 0.0;
  for (const Scene& scene : scenes(pdem::ContactParameters{})) {
    pdem::System reference = make_system(scene, InstructionSet::scalar);
    const OnsetTotals expected_onsets = run_300_steps(reference);
    onsets_seen += expected_onsets.magnitude;
    const pdem::EnergyLedger expected = reference.ledger();
    for (InstructionSet set : instruction_sets()) {
      if (set == InstructionSet::scalar) continue;
      const std::string what = scene.name + ", " + pdem::instruction_set_name(set);
      pdem::System system = make_system(scene, set);
      const OnsetTotals onsets = run_300_steps(system);
      for (std::size_t w = 0; w < onsets.per_wall.size(); ++w)
        EXPECT_LT(norm(onsets.per_wall[w] - expected_onsets.per_wall[w]), 1e-9 * expected_onsets.magnitude)
            << what << " wall " << w;
      double scale = 0.0;
      for (int i = 0; i < static_cast<int>(system.size()); ++i) scale = std::max(scale, norm(reference.contact_force(i)));
      for (int i = 0; i < static_cast<int>(system.size()); ++i) {
        EXPECT_LT(norm(system.contact_force(i) - reference.contact_force(i)), 1e-7 * scale) << what << " grain " << i;
        // At the minimum image: the two may wrap a grain at different builds.
        const Vec3<double> apart = nearest_separation(system.particle(i).position - reference.particle(i).position,
                                                      scene.config.periodic);
        EXPECT_LT(norm(apart), 1e-12) << what << " grain " << i;
      }
      const pdem::EnergyLedger e = system.ledger();
      const double tolerance = 1e-9 * expected.throughput();
      EXPECT_NEAR(e.collision_grain, expected.collision_grain, tolerance) << what;
      EXPECT_NEAR(e.collision_wall, expected.collision_wall, tolerance) << what;
      EXPECT_NEAR(e.friction_grain, expected.friction_grain, tolerance) << what;
      EXPECT_NEAR(e.friction_wall, expected.friction_wall, tolerance) << what;
      EXPECT_NEAR(e.wall_work, expected.wall_work, tolerance) << what;
    }
  }
  EXPECT_GT(onsets_seen, 0.0);  // the scenes' grains do hit walls
}

// The grains' momentum changes, step by step, by exactly what the walls
// gave them (Newton's third law cancels the pairs, their onset impulses
// included): the trapezoid of the walls' forces, their onset impulses
// (WallLoad::onset_impulse: what a host that integrates a wall, as the
// damper's enclosure, must apply) and gravity, to round-off. Every kernel,
// every scene, 300 steps.
TEST(Boundaries, GrainsMomentumChangesByWhatTheWallsGave) {
  for (const Scene& scene : scenes(pdem::ContactParameters{})) {
    for (InstructionSet set : instruction_sets()) {
      const std::string what = scene.name + ", " + pdem::instruction_set_name(set);
      pdem::System system = make_system(scene, set);
      const double dt = 2e-7;
      auto momentum = [&] {
        Vec3<double> p{0.0, 0.0, 0.0};
        for (int i = 0; i < static_cast<int>(system.size()); ++i)
          p = p + system.particle(i).mass * system.particle(i).velocity;
        return p;
      };
      auto walls_force = [&] {  // on the grains
        Vec3<double> f{0.0, 0.0, 0.0};
        for (const pdem::WallLoad& load : system.wall_loads()) f = f - load.force;
        return f;
      };
      double mass = 0.0;
      for (int i = 0; i < static_cast<int>(system.size()); ++i) mass += system.particle(i).mass;
      const Vec3<double> weight{0.0, 0.0, -mass * scene.config.gravity};
      // Round-off is relative to the grains' momenta, or to the walls'
      // impulses where they are larger.
      double worst = 0.0, scale = 0.0, onsets = 0.0;
      for (int i = 0; i < static_cast<int>(system.size()); ++i)
        scale += system.particle(i).mass * norm(system.particle(i).velocity);
      for (int k = 0; k < 300; ++k) {
        const Vec3<double> p0 = momentum(), f0 = walls_force();
        system.step(dt);
        Vec3<double> given = 0.5 * dt * (f0 + walls_force()) + dt * weight;
        for (const pdem::WallLoad& load : system.wall_loads()) {
          given = given - load.onset_impulse;
          onsets += norm(load.onset_impulse);
        }
        worst = std::max(worst, norm(momentum() - p0 - given));
        scale = std::max(scale, norm(given));
      }
      if (!scene.config.walls.empty()) {
        EXPECT_GT(onsets, 0.0) << what;
      }
      EXPECT_LT(worst, 1e-12 * scale) << what;
      std::printf("%s: largest momentum error %.3g of %.3g kg m/s; onset impulses %.3g N s in all\n", what.c_str(), worst,
                  scale, onsets);
    }
  }
}

// Runs a scene for `duration` seconds in steps of dt; its ledger, and the
// walls' work as the time integral (trapezoid) of the power the wall loads
// report, plus the work of each step's onset impulse at the wall's velocity.
struct LedgerRun {
  pdem::EnergyLedger ledger;
  double work_from_power;
};
LedgerRun run_ledger(const Scene& scene, InstructionSet set, double dt, double duration) {
  pdem::System system = make_system(scene, set);
  auto power = [&] {
    double total = 0.0;
    for (const pdem::WallLoad& load : system.wall_loads()) total += load.power;
    return total;
  };
  double work = 0.0, before = power();
  for (int k = 0; k < static_cast<int>(std::lround(duration / dt)); ++k) {
    system.step(dt);
    const double after = power();
    work -= 0.5 * dt * (before + after);  // the grains' power on the walls, negated
    before = after;
    const auto loads = system.wall_loads();
    for (std::size_t w = 0; w < loads.size(); ++w)
      work -= dot(loads[w].onset_impulse, system.config().walls[w].velocity);
  }
  return {system.ledger(), work};
}

// The ledger closes where walls move on their own (sliding floor and
// ceiling, a rising floor, a sliding side wall) and across periods: every
// channel is booked; the walls' work is minus the integral of the power their
// loads report (the ledger books the trapezoid of each wall's force along its
// displacement: with the frame at rest the same sum, so this checks that the
// loads and the ledger see one velocity, not the physics); and the residual
// is the integrator's: it falls as dt^2 (measured 3.9x from t_c/35 to
// t_c/70, with the onset correction; its contacts are mostly old, and the
// correction's share of the residual small), which a channel booked
// wrongly, or energy lost across a period, would not.
TEST(Boundaries, LedgerClosesWithWallsThatMoveOnTheirOwn) {
  for (const Scene& scene : scenes(pdem::ContactParameters{})) {
    for (InstructionSet set : instruction_sets()) {
      const std::string what = scene.name + ", " + pdem::instruction_set_name(set);
      const LedgerRun run = run_ledger(scene, set, 2e-7, 4e-4);
      const pdem::EnergyLedger& e = run.ledger;
      EXPECT_GT(e.collision_grain, 0.0) << what;
      EXPECT_GT(e.friction_grain, 0.0) << what;
      if (scene.config.walls.empty()) {
        EXPECT_EQ(e.wall_work, 0.0) << what;
      } else {
        EXPECT_GT(e.collision_wall, 0.0) << what;
        EXPECT_GT(e.friction_wall, 0.0) << what;
        EXPECT_NE(e.wall_work, 0.0) << what;
      }
      EXPECT_NEAR(e.wall_work, run.work_from_power, 1e-9 * e.throughput()) << what;
    }
    const double r1 = std::fabs(run_ledger(scene, InstructionSet::scalar, 2e-7, 4e-4).ledger.residual());
    const double r2 = std::fabs(run_ledger(scene, InstructionSet::scalar, 1e-7, 4e-4).ledger.residual());
    std::printf("%s: residual %.3g J at dt = 2e-7 s, %.3g J at 1e-7 s (order %.2f)\n", scene.name.c_str(), r1, r2,
                std::log2(r1 / r2));
    EXPECT_GT(std::log2(r1 / r2), 1.5) << scene.name;
  }
}

// The frame carries every wall: a frame moving at u (set_wall_frame, then
// step(dt, frame_end)) gives the trajectory of the same walls with u added
// to their own velocities, up to the rounding of the two ways of adding up
// their positions; and its ledger closes as well.
TEST(Boundaries, AMovingFrameIsTheWallsMovingTogether) {
  const Scene scene = scenes(pdem::ContactParameters{})[2];  // the hopper
  const Vec3<double> u{0.03, -0.02, 0.01};
  Scene own = scene;
  for (pdem::WallPlane& wall : own.config.walls) wall.velocity = wall.velocity + u;
  for (InstructionSet set : instruction_sets()) {
    const std::string what = pdem::instruction_set_name(set);
    pdem::System framed = make_system(scene, set), moving = make_system(own, set);
    framed.set_wall_frame({{0.0, 0.0, 0.0}, u});
    const double dt = 2e-7;
    for (int k = 1; k <= 3000; ++k) framed.step(dt, pdem::WallFrame{(k * dt) * u, u});
    for (int k = 1; k <= 3000; ++k) moving.step(dt);
    for (int i = 0; i < static_cast<int>(framed.size()); ++i)
      EXPECT_LT(norm(framed.particle(i).position - moving.particle(i).position), 1e-12) << what << " grain " << i;
    const pdem::EnergyLedger a = framed.ledger(), b = moving.ledger();
    EXPECT_NE(a.wall_work, 0.0) << what;
    EXPECT_NEAR(a.wall_work, b.wall_work, 1e-9 * b.throughput()) << what;
    EXPECT_NEAR(a.collision_wall, b.collision_wall, 1e-9 * b.throughput()) << what;
    EXPECT_NEAR(a.friction_wall, b.friction_wall, 1e-9 * b.throughput()) << what;
    EXPECT_NEAR(a.residual(), b.residual(), 1e-9 * b.throughput()) << what;
  }
}

// A period must hold three cells of the list's reach 2 R (1 + skin_fraction).
TEST(Boundaries, RefusesAGrainTooLargeForThePeriod) {
  pdem::SystemConfig config;
  config.walls.clear();
  config.gravity = 0.0;
  config.periodic[1] = {0.0, 0.0066};  // 6 R (1 + 0.1) for R = 1 mm
  pdem::System system(config);
  pdem::ParticleState grain;
  grain.radius = 1e-3;
  EXPECT_NO_THROW(system.add_particle(grain));
  grain.radius = 1.01e-3;
  try {
    system.add_particle(grain);
    ADD_FAILURE() << "a grain of radius 1.01 mm was taken into a period of 6.6 mm";
  } catch (const pdem::Error& e) {
    EXPECT_NE(std::string(e.what()).find("the period along y must be at least 6 (1 + skin_fraction) radii"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
