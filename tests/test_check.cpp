// SPDX-License-Identifier: MIT
// pdem check's pieces: the scene a result records (meta.scene_resolved) is
// the scene that ran, every key included, and the comparison's tolerances
// follow the results' own uncertainties.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <string>

#include "check.hpp"
#include "output.hpp"
#include "scene.hpp"

namespace {

using pdem::damper::PointResult;
using pdem::damper::Scene;

TEST(ResolvedScene, NamesEveryKey) {
  const nlohmann::json resolved = pdem::damper::resolved_scene_json(Scene{});
  for (const std::string& entry : pdem::damper::scene_keys()) {
    const std::string name = entry.substr(0, entry.find(':'));
    const std::string section = name.substr(0, name.find('.')), key = name.substr(name.find('.') + 1);
    EXPECT_TRUE(resolved.contains(section) && resolved.at(section).contains(key)) << name;
  }
}

TEST(ResolvedScene, RebuildsTheSceneThatRan) {
  Scene s;
  for (const char* o : {"enclosure.height=0.282", "grains.total_mass=0.227", "grains.count=50", "contact.gamma_n=0",
                        "run.dt=5e-7", "contact.torque_arm=contact_point", "drive.mode=prescribed", "run.ledger=false"})
    pdem::damper::apply_override(s, o);
  const Scene back = pdem::damper::scene_of_result({{"scene_resolved", pdem::damper::resolved_scene_json(s)}});
  EXPECT_EQ(pdem::damper::resolved_scene_json(back), pdem::damper::resolved_scene_json(s));
  EXPECT_EQ(back.grain_diameter(), s.grain_diameter());
  EXPECT_EQ(back.hertz_stiffness(), s.hertz_stiffness());
  EXPECT_TRUE(back.contact.onset_correction);
}

// A result from before contact.onset_correction ran without it, and is rerun so.
TEST(ResolvedScene, ReadsAResultWithoutTheOnsetCorrectionAsPlainVerlet) {
  nlohmann::json resolved = pdem::damper::resolved_scene_json(Scene{});
  resolved.at("contact").erase("onset_correction");
  EXPECT_FALSE(pdem::damper::scene_of_result({{"scene_resolved", resolved}}).contact.onset_correction);
}

PointResult point(double z_amp, double energy) {
  PointResult p;
  p.f = 15, p.dt = 1e-6, p.converged = true, p.measured_cycles = 30;
  p.z_amp = z_amp, p.z_amp_std = 0.03 * z_amp, p.z_amp_sem = 0.01 * z_amp;
  p.E_coll = energy, p.E_fric = energy, p.E_dashpot = energy, p.W_base = 3 * energy;
  p.E_coll_sem = p.E_fric_sem = p.E_dashpot_sem = 0.01 * energy, p.W_base_sem = 0.03 * energy;
  p.stored_change = 1e-3 * energy;
  p.ledger_residual_ratio = 1e-4;
  return p;
}

bool all_pass(const std::vector<pdem::damper::FieldCheck>& checks, const std::string& except = "") {
  for (const auto& c : checks)
    if (!c.passed && c.field != except) return false;
  return true;
}

TEST(CompareFields, PassesWithinAndFailsBeyondTheUncertainties) {
  // Standard errors of 1 % on both sides: 3 sqrt(2) % = 4.2 % allowed.
  const double tolerance = 0.02;
  EXPECT_TRUE(all_pass(pdem::damper::compare_points(0, point(0.03, 2.0), point(0.03, 2.0), tolerance)));
  EXPECT_TRUE(all_pass(pdem::damper::compare_points(0, point(0.03, 2.0), point(0.0312, 2.0), tolerance)));
  const auto far = pdem::damper::compare_points(0, point(0.03, 2.0), point(0.0315, 2.0), tolerance);
  EXPECT_FALSE(all_pass(far));
  EXPECT_TRUE(all_pass(far, "z_amp"));
  EXPECT_FALSE(all_pass(pdem::damper::compare_points(0, point(0.03, 2.0), point(0.03, 2.2), tolerance)));
  PointResult leaky = point(0.03, 2.0);
  leaky.ledger_residual_ratio = 3e-4;  // the ledger closes worse than twice as well as before
  EXPECT_FALSE(all_pass(pdem::damper::compare_points(0, point(0.03, 2.0), leaky, tolerance)));
}

TEST(CompareFields, AReferenceCannotWidenTheCheck) {
  // A reference that claims enormous (or non-finite) standard errors is
  // held to the larger of the rerun's own error and half the tolerance:
  // 3 sqrt(1 + 1) % here, so a 5 % difference still fails.
  const double tolerance = 0.02;
  for (const double claimed : {1e300, std::numeric_limits<double>::infinity(), std::nan("")}) {
    PointResult reference = point(0.03, 2.0);
    reference.z_amp_sem = reference.E_coll_sem = claimed;
    const auto checks = pdem::damper::compare_points(0, reference, point(0.0315, 2.1), tolerance);
    for (const auto& c : checks)
      if (c.field == "z_amp" || c.field == "E_coll") {
        EXPECT_FALSE(c.passed) << c.field << ", claimed " << claimed;
      }
  }
}

}  // namespace
