// SPDX-License-Identifier: MIT
// A sweep's cases (--grid crossed with --zip), its shards, the points'
// JSON read back, and the grains that grains.total_mass resolves to
// (docs/physics.md, The device, paper Fig. 4: N varies at constant m_p).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "csv_header.hpp"
#include "damper.hpp"
#include "measurement.hpp"
#include "output.hpp"
#include "scene.hpp"
#include "sweep.hpp"

namespace {

using pdem::damper::apply_override;
using pdem::damper::GridAxis;
using pdem::damper::parse_grid;
using pdem::damper::Scene;
using pdem::damper::SceneError;
using pdem::damper::SweepCase;
using Keys = std::vector<std::pair<std::string, std::string>>;

// No grains: building the cases checks them without settling anything.
Scene empty_scene() {
  Scene s;
  s.grains.count = 0;
  return s;
}

std::string refusal(const std::function<void()>& action) {
  try {
    action();
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(not refused)";
}

TEST(SweepAxes, ParseKeyAndValuesAsWritten) {
  const GridAxis axis = parse_grid("enclosure.mass=2.37,2.5e0,3", "--zip");
  EXPECT_EQ(axis.key, "enclosure.mass");
  EXPECT_EQ(axis.values, (std::vector<std::string>{"2.37", "2.5e0", "3"}));
  EXPECT_NE(refusal([] { parse_grid("enclosure.mass", "--zip"); }).find("--zip expects section.key=v1,v2,..."),
            std::string::npos);
  EXPECT_NE(refusal([] { parse_grid("=1,2"); }).find("--grid expects"), std::string::npos);
}

TEST(SweepCases, GridCombinationsCrossedWithTheZipValuesInOrder) {
  const std::vector<GridAxis> grid{parse_grid("enclosure.dashpot=5,10"), parse_grid("contact.mu=0.1,0.2,0.3")};
  const std::vector<GridAxis> zip{parse_grid("enclosure.spring=20000,21500", "--zip"),
                                  parse_grid("enclosure.mass=2,2.37", "--zip")};
  const std::vector<SweepCase> cases = pdem::damper::sweep_cases(empty_scene(), grid, zip);
  // 2 x 3 grid combinations, each with the 2 zipped pairs: 12, not 2 x 3 x 2 x 2 = 24.
  ASSERT_EQ(cases.size(), 12u);
  EXPECT_EQ(
      cases.front().keys,
      (Keys{
          {"enclosure.dashpot", "5"}, {"contact.mu", "0.1"}, {"enclosure.spring", "20000"}, {"enclosure.mass", "2"}}));
  // The first grid axis varies slowest, the zip group fastest: case 7 is
  // dashpot 10 (7 / 6 = 1), mu 0.1 ((7 / 2) % 3 = 0), the second zip pair.
  EXPECT_EQ(cases[7].keys, (Keys{{"enclosure.dashpot", "10"},
                                 {"contact.mu", "0.1"},
                                 {"enclosure.spring", "21500"},
                                 {"enclosure.mass", "2.37"}}));
  EXPECT_EQ(cases[7].scene.enclosure.dashpot, 10.0);
  EXPECT_EQ(cases[7].scene.contact.mu, 0.1);
  EXPECT_EQ(cases[7].scene.enclosure.spring, 21500.0);
  EXPECT_EQ(cases[7].scene.enclosure.mass, 2.37);
  EXPECT_EQ(cases[11].scene.contact.mu, 0.3);
  EXPECT_EQ(cases[11].scene.enclosure.mass, 2.37);
  EXPECT_EQ(cases[10].scene.enclosure.mass, 2.0);
}

TEST(SweepCases, ZipAloneGivesOneCasePerValueAndNoAxesOneCase) {
  const std::vector<SweepCase> zipped = pdem::damper::sweep_cases(
      empty_scene(), {},
      {parse_grid("contact.gamma_n=0,3660,1e4", "--zip"), parse_grid("contact.gamma_t=0,10980,3e4", "--zip")});
  ASSERT_EQ(zipped.size(), 3u);
  EXPECT_EQ(zipped[2].keys, (Keys{{"contact.gamma_n", "1e4"}, {"contact.gamma_t", "3e4"}}));
  EXPECT_EQ(zipped[2].scene.contact.gamma_n, 1e4);
  EXPECT_EQ(zipped[2].scene.contact.gamma_t, 3e4);
  const std::vector<SweepCase> plain = pdem::damper::sweep_cases(empty_scene(), {}, {});
  ASSERT_EQ(plain.size(), 1u);
  EXPECT_TRUE(plain.front().keys.empty());
}

TEST(SweepCases, RefuseZipAxesOfUnequalLengthsAndAKeyGivenTwice) {
  const std::string unequal = refusal([] {
    pdem::damper::sweep_cases(
        empty_scene(), {}, {parse_grid("enclosure.spring=1,2", "--zip"), parse_grid("enclosure.mass=1,2,3", "--zip")});
  });
  EXPECT_NE(unequal.find("--zip axes must have equal lengths: enclosure.spring has 2 values, enclosure.mass has 3"),
            std::string::npos)
      << unequal;
  const std::string across = refusal([] {
    pdem::damper::sweep_cases(empty_scene(), {parse_grid("enclosure.mass=1,2")},
                              {parse_grid("enclosure.mass=3,4", "--zip")});
  });
  EXPECT_NE(across.find("scene key enclosure.mass is given twice (--grid and --zip)"), std::string::npos) << across;
  const std::string twice = refusal([] {
    pdem::damper::sweep_cases(empty_scene(), {parse_grid("contact.mu=1"), parse_grid("contact.mu=2")}, {});
  });
  EXPECT_NE(twice.find("scene key contact.mu is given twice (--grid and --grid)"), std::string::npos) << twice;
  EXPECT_NE(refusal([] {
              pdem::damper::sweep_cases(empty_scene(), {parse_grid("contact.mu=0.3,-1")}, {});
            }).find("contact.mu"),
            std::string::npos);
}

TEST(Shards, ParseKOfNAndRefuseAnythingElse) {
  const pdem::damper::Shard shard = pdem::damper::parse_shard("2/3");
  EXPECT_EQ(shard.index, 2u);
  EXPECT_EQ(shard.count, 3u);
  for (const char* bad : {"0/3", "4/3", "1/0", "3", "a/b", "-1/3", "+1/3", "1/3x", " 1/3", "1/", "/3"})
    EXPECT_NE(refusal([&] { pdem::damper::parse_shard(bad); }).find("--shard expects K/N"), std::string::npos) << bad;
}

TEST(Shards, InterleaveThePointsSoThatEachIsInExactlyOne) {
  // Point k belongs to share k % N + 1: with N = 3, points 0..9 go to 1 2 3 1 2 3 1 2 3 1.
  for (std::size_t k = 0; k < 10; ++k) {
    int holders = 0;
    for (std::size_t share = 1; share <= 3; ++share)
      if (pdem::damper::Shard{share, 3}.holds(k)) {
        ++holders;
        EXPECT_EQ(share, k % 3 + 1);
      }
    EXPECT_EQ(holders, 1) << k;
  }
}

// Five grains, settled briefly, each point run 3 cycles (blocks of one).
Scene five_grains() {
  Scene s;
  s.grains.count = 5;
  s.run.settle_max_time = 0.2;
  s.run.max_cycles = 2;
  s.run.block_cycles = 1;
  return s;
}

TEST(Shards, ComputeEachPointExactlyAsTheWholeSweep) {
  // Five grains, three seeds: each case's settled bed differs. Shard 2/4 of
  // the 6 points holds indices 1 and 5 (cases 0 and 2) and settles only
  // those cases; its numbers must be the whole sweep's bit for bit.
  const std::vector<SweepCase> cases = pdem::damper::sweep_cases(five_grains(), {parse_grid("grains.seed=1,2,3")}, {});
  const std::vector<double> f{15.0, 20.0};
  const auto whole = pdem::damper::run_sweep(cases, f, 0);
  const auto share = pdem::damper::run_sweep(cases, f, 0, {2, 4});
  ASSERT_EQ(whole.size(), 6u);
  ASSERT_EQ(share.size(), 2u);
  EXPECT_NE(whole[1].result.bed_height, whole[5].result.bed_height);  // the seeds give different beds
  for (const auto& p : share) {
    const auto& reference = whole.at(p.index);
    EXPECT_EQ(p.index % 4, 1u);
    EXPECT_EQ(p.grid, reference.grid);
    EXPECT_EQ(p.result.f, reference.result.f);
    EXPECT_EQ(p.result.z_amp, reference.result.z_amp) << p.index;
    EXPECT_EQ(p.result.E_coll, reference.result.E_coll) << p.index;
    EXPECT_EQ(p.result.E_fric, reference.result.E_fric) << p.index;
    EXPECT_EQ(p.result.ledger_residual, reference.result.ledger_residual) << p.index;
    EXPECT_EQ(p.result.bed_height, reference.result.bed_height) << p.index;
    EXPECT_EQ(p.result.steps, reference.result.steps) << p.index;
  }
  EXPECT_EQ(share[0].index, 1u);
  EXPECT_EQ(share[1].index, 5u);
  EXPECT_EQ(share[1].grid, (Keys{{"grains.seed", "3"}}));
  EXPECT_EQ(share[1].result.f, 20.0);
}

// A continued sweep (--continue): each case's first frequency starts from
// the settled bed, as in a sweep of independent points, and each later one
// from where the one before ended, exactly as a hand-made chain of the same
// calls; its ledger still closes; it cannot be sharded.
TEST(ContinuedSweep, RunsEachCaseAsOneChainOfFrequencies) {
  const std::vector<SweepCase> cases = pdem::damper::sweep_cases(five_grains(), {parse_grid("grains.seed=1,2")}, {});
  const std::vector<double> f{15.0, 20.0, 25.0};
  using pdem::damper::DriveStart;
  const auto independent = pdem::damper::run_sweep(cases, f, 0);
  const auto continued = pdem::damper::run_sweep(cases, f, 0, {}, {}, DriveStart::continued);
  ASSERT_EQ(continued.size(), 6u);
  for (std::size_t c = 0; c < 2; ++c) {
    EXPECT_EQ(continued[3 * c].result.z_amp, independent[3 * c].result.z_amp) << "case " << c;
    EXPECT_EQ(continued[3 * c].result.E_coll, independent[3 * c].result.E_coll) << "case " << c;
    for (std::size_t k = 3 * c + 1; k < 3 * c + 3; ++k) {
      EXPECT_EQ(continued[k].result.f, f[k % 3]);
      EXPECT_NE(continued[k].result.z_amp, independent[k].result.z_amp) << k << ": not continued";
      // The ledger books the change of drive as it books a start: the
      // residual, against what the collisions and friction dissipated over
      // the point, is of the order of the first point's, which starts from
      // the settled bed at 15 Hz and collides as hard (the integrator's error
      // at t_c/25, here 3e-3 of it). A baseline taken wrongly at the change
      // would show the spring's or the enclosure's energy, 1e2 J.
      auto residual_share = [](const pdem::damper::PointResult& r) {
        return std::fabs(r.ledger_residual) / ((r.E_coll + r.E_fric) * static_cast<double>(r.cycles));
      };
      EXPECT_LT(residual_share(continued[k].result), 3.0 * residual_share(independent[3 * c].result)) << k;
    }
  }
  // The chain by hand, for case 1.
  pdem::damper::Damper damper(cases[1].scene);
  damper.settle();
  pdem::damper::measure_stationary(damper, 15.0);
  const double base = damper.base_height(), enclosure = damper.enclosure_height();
  damper.continue_drive(20.0);  // as measure_stationary does next: at t = 0 a second call changes nothing
  EXPECT_NEAR(damper.base_height(), base, 1e-15) << "the base jumped at the change of frequency";
  EXPECT_EQ(damper.enclosure_height(), enclosure);
  const pdem::damper::PointResult second = pdem::damper::measure_stationary(damper, 20.0, {}, DriveStart::continued);
  EXPECT_EQ(second.z_amp, continued[4].result.z_amp);
  EXPECT_EQ(second.E_fric, continued[4].result.E_fric);
  EXPECT_EQ(second.steps, continued[4].result.steps);
  EXPECT_THROW(pdem::damper::run_sweep(cases, f, 0, {2, 4}, {}, DriveStart::continued), SceneError);
  // Prescribed mode: each cycle ends with the enclosure at +A and at rest,
  // where the next frequency starts it.
  Scene prescribed = cases[1].scene;
  apply_override(prescribed, "drive.mode=prescribed");
  pdem::damper::Damper shaken(prescribed);
  shaken.settle();
  pdem::damper::measure_stationary(shaken, 15.0);
  EXPECT_NEAR(shaken.enclosure_height(), prescribed.drive.amplitude, 1e-12);
  EXPECT_NEAR(shaken.enclosure_velocity(), 0.0, 1e-12);
  const pdem::damper::PointResult next = pdem::damper::measure_stationary(shaken, 20.0, {}, DriveStart::continued);
  EXPECT_TRUE(std::isfinite(next.z_amp));
  EXPECT_NEAR(next.z_amp, prescribed.drive.amplitude, 1e-9);  // imposed
  EXPECT_GT(next.E_coll, 0.0);
}

TEST(PointOutput, JsonReadsBackToTheSameNumbersAndTheCsvStartsWithIndexAndKeys) {
  pdem::damper::SweepPoint point{{{"enclosure.dashpot", "1e1"}}, {}, 7, {}};
  point.result.f = 12.5;
  point.result.z_amp = 0.1 + 0.2;  // not a short decimal
  point.result.cycles = 40;
  point.result.converged = true;
  point.result.M_eff = std::nan("");
  const pdem::damper::SweepPoint back =
      pdem::damper::point_from_json(nlohmann::json::parse(pdem::damper::point_json(point).dump()));
  EXPECT_EQ(back.index, 7u);
  EXPECT_EQ(back.result.f, 12.5);
  EXPECT_EQ(back.result.z_amp, 0.1 + 0.2);
  EXPECT_EQ(back.result.cycles, 40);
  EXPECT_TRUE(back.result.converged);
  EXPECT_FALSE(back.result.settled);
  EXPECT_TRUE(std::isnan(back.result.M_eff));
  EXPECT_EQ(pdem::damper::point_json(point)["enclosure.dashpot"], 10.0);
  const std::string csv = pdem::damper::points_csv({point});
  EXPECT_EQ(csv.substr(0, csv.find(",f,") + 3), "index,enclosure.dashpot,f,");
  const std::size_t row = csv.find('\n') + 1;  // one header line; the units are the JSON's
  EXPECT_EQ(csv.substr(row, 14), "7,1e1,12.5,0.3");
  const nlohmann::json units = pdem::damper::csv_units(csv);
  EXPECT_EQ(units.at("enclosure.dashpot"), "N s/m");
  EXPECT_EQ(units.at("f"), "Hz");
  EXPECT_EQ(units.at("E_coll"), "J/cycle");
  EXPECT_EQ(units.size(), static_cast<std::size_t>(std::count(csv.begin(), csv.begin() + row, ',') + 1));
  EXPECT_EQ(csv.back(), '\n');
  EXPECT_EQ(csv[csv.size() - 2], ',');  // the last column, error, empty for a measured point
}

// A failed point: its frequency and its error, nothing measured; the error
// is quoted in CSV where it holds commas or quotes.
TEST(PointOutput, AFailedPointHoldsItsErrorAndNoResult) {
  pdem::damper::SweepPoint point{{{"contact.kn", "1e3"}}, {}, 3, "sweep point 3 (f = 15 Hz, contact.kn = 1e3): \"deep\""};
  point.result.f = 15.0;
  point.result.z_amp = 0.1;  // not measured: must not be written
  const nlohmann::json j = pdem::damper::point_json(point);
  EXPECT_EQ(j["f"], 15.0);
  EXPECT_TRUE(j["z_amp"].is_null());
  EXPECT_TRUE(j["converged"].is_null());
  EXPECT_EQ(j["error"], point.error);
  const pdem::damper::SweepPoint back = pdem::damper::point_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(back.error, point.error);
  EXPECT_EQ(back.result.f, 15.0);
  EXPECT_EQ(back.result.z_amp, 0.0);
  const std::string csv = pdem::damper::points_csv({point});
  const std::string row = csv.substr(csv.find('\n') + 1);  // after the header line
  EXPECT_EQ(row.substr(0, 13), "3,1e3,15,,,,,");
  EXPECT_NE(row.find(",\"sweep point 3 (f = 15 Hz, contact.kn = 1e3): \"\"deep\"\"\"\n"), std::string::npos) << row;
}

// Every column any CSV writes has its unit; a new one without it is an error.
TEST(PointOutput, EveryFieldHasAUnit) {
  EXPECT_EQ(pdem::damper::field_unit("E_coll"), "J/cycle");
  EXPECT_EQ(pdem::damper::field_unit("enclosure.height"), "m");
  EXPECT_EQ(pdem::damper::field_unit("contact.gamma_n"), "kg m^-1/2 s^-1");
  EXPECT_THROW(pdem::damper::field_unit("no_such_field"), std::logic_error);
  EXPECT_THROW(pdem::damper::field_unit("grains.no_such_key"), pdem::damper::SceneError);
}

// Fig. 4: m_p = 0.227 kg over N grains of the paper's steel (8028 kg/m^3):
// d = 0.006 (250 / N)^(1/3) m and, Hertz, k_n = 4.02e9 sqrt(d / 0.006).
TEST(TotalMass, GivesTheFigure4DiametersAndStiffnesses) {
  for (const int n : {10, 25, 50, 100, 250}) {
    Scene s;
    apply_override(s, "grains.total_mass=0.227");
    apply_override(s, "grains.count=" + std::to_string(n));
    const double d = 0.006 * std::cbrt(250.0 / n);
    EXPECT_NEAR(s.grain_diameter() / d, 1.0, 1e-14) << n;
    EXPECT_NEAR(s.grain_mass() / (0.227 / n), 1.0, 1e-15) << n;
    EXPECT_NEAR(s.hertz_stiffness() / (4.02e9 * std::sqrt(d / 0.006)), 1.0, 1e-14) << n;
    EXPECT_NEAR(s.grain_density(), 8028.48, 0.01) << n;
    EXPECT_EQ(s.system_config().contact.kn, s.hertz_stiffness());
  }
  Scene ten;
  apply_override(ten, "grains.total_mass=0.227");
  apply_override(ten, "grains.count=10");
  EXPECT_NEAR(ten.grain_diameter(), 0.017544, 1e-6);
  EXPECT_NEAR(ten.hertz_stiffness(), 6.874e9, 1e6);
  Scene all;
  apply_override(all, "grains.total_mass=0.227");
  EXPECT_NEAR(all.grain_diameter(), 0.006, 1e-17);  // 250 grains: back to the paper's, to round-off
  EXPECT_NEAR(all.hertz_stiffness(), 4.02e9, 1e-5);
  EXPECT_EQ(all.stiffness_rule(), "hertz: k_n = 4.02e+09 * sqrt(d / 0.006)");
}

TEST(TotalMass, GivesTheSameGrainsWhateverTheOrderOfTheOverrides) {
  Scene first, second;
  apply_override(first, "grains.total_mass=0.227");
  apply_override(first, "grains.count=10");
  apply_override(second, "grains.count=10");
  apply_override(second, "grains.total_mass=0.227");
  EXPECT_EQ(first.grain_diameter(), second.grain_diameter());
  EXPECT_EQ(first.grain_mass(), second.grain_mass());
  EXPECT_EQ(first.hertz_stiffness(), second.hertz_stiffness());
  EXPECT_NEAR(first.grain_diameter(), 0.006 * std::cbrt(25.0), 1e-16);
}

TEST(TotalMass, FixedScalingHoldsTheStiffnessAndYoungFollowsTheDiameter) {
  Scene fixed;
  apply_override(fixed, "grains.total_mass=0.227");
  apply_override(fixed, "grains.count=10");
  apply_override(fixed, "contact.kn_scaling=fixed");
  EXPECT_NEAR(fixed.grain_diameter(), 0.006 * std::cbrt(25.0), 1e-16);
  EXPECT_EQ(fixed.hertz_stiffness(), 4.02e9);
  EXPECT_EQ(fixed.stiffness_rule(), "fixed: k_n = 4.02e+09");
  // From the material: E sqrt(d / 2) / (3 (1 - nu^2)), 4.02e9 at 6 mm (docs/physics.md, The device).
  Scene young;
  apply_override(young, "contact.young=2.03e11");
  EXPECT_NEAR(young.hertz_stiffness(), 4.02e9, 0.01e9);
  apply_override(young, "grains.total_mass=0.227");
  apply_override(young, "grains.count=10");
  const double d = 0.006 * std::cbrt(25.0);
  EXPECT_NEAR(young.hertz_stiffness() / (2.03e11 * std::sqrt(d / 2) / (3 * (1 - 0.28 * 0.28))), 1.0, 1e-14);
  apply_override(young, "contact.kn_scaling=fixed");
  EXPECT_NEAR(young.hertz_stiffness() / (2.03e11 * std::sqrt(0.003) / (3 * (1 - 0.28 * 0.28))), 1.0, 1e-15);
}

TEST(TotalMass, UsesAGivenDensityWinsOverMassAndIsIgnoredWithoutGrains) {
  Scene s;
  apply_override(s, "grains.density=7800");
  apply_override(s, "grains.total_mass=0.2");
  apply_override(s, "grains.count=50");
  EXPECT_NEAR(s.grain_diameter(), std::cbrt(6.0 / std::numbers::pi * 0.004 / 7800), 1e-17);
  apply_override(s, "grains.mass=1e-3");  // clears the density; total_mass still decides the mass
  EXPECT_NEAR(s.grain_mass(), 0.004, 1e-18);
  EXPECT_NEAR(s.grain_diameter(), 0.006 * std::cbrt(4.0), 1e-16);
  apply_override(s, "grains.count=0");
  EXPECT_EQ(s.grain_diameter(), 0.006);
  EXPECT_EQ(s.grain_mass(), 1e-3);
}

TEST(TotalMass, RefusesGrainsTooLargeForTheEnclosure) {
  Scene s;
  apply_override(s, "grains.total_mass=0.227");
  // One grain of 0.227 kg is 37.8 mm across; the box is 36.75 mm wide.
  const std::string message = refusal([&] { apply_override(s, "grains.count=1"); });
  EXPECT_NE(message.find("grains.total_mass = 0.227 kg and grains.count = 1 give grains of diameter 0.0377976 m"),
            std::string::npos)
      << message;
}

TEST(TotalMass, TheDamperInsertsGrainsOfTheDerivedSizeAndMass) {
  Scene s;
  apply_override(s, "grains.total_mass=0.227");
  apply_override(s, "grains.count=10");
  pdem::damper::Damper damper(s);
  ASSERT_EQ(damper.grains().size(), 10u);
  for (std::int32_t id = 0; id < 10; ++id) {
    EXPECT_EQ(damper.grains().particle(id).radius, 0.5 * s.grain_diameter());
    EXPECT_EQ(damper.grains().particle(id).mass, 0.0227);
  }
  EXPECT_NEAR(damper.grain_mass_total(), 0.227, 1e-15);
  const nlohmann::json grains = pdem::damper::grains_json(s);
  EXPECT_EQ(grains["diameter"], s.grain_diameter());
  EXPECT_NEAR(grains["kn"].get<double>(), 6.874e9, 1e6);
  EXPECT_NEAR(grains["total_mass"].get<double>(), 0.227, 1e-15);
  EXPECT_EQ(grains["kn_rule"], "hertz: k_n = 4.02e+09 * sqrt(d / 0.006)");
}

}  // namespace
