// SPDX-License-Identifier: MIT
// parse_scene (the fuzz target's entry) follows load_scene's rules: on every
// repository scene and every seed of the fuzz corpus both give the same scene,
// or both refuse it with the same message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "scene.hpp"

namespace {

using pdem::damper::Scene;

// Every field, doubles exactly (hexfloat).
std::string dump(const Scene& s) {
  std::ostringstream o;
  o << std::hexfloat;
  o << s.grains.count << ' ' << s.grains.diameter << ' ' << s.grains.mass << ' ' << s.grains.density << ' '
    << s.grains.total_mass << ' ' << s.grains.seed << '\n'
    << s.contact.kn << ' ' << s.contact.young << ' ' << s.contact.poisson << ' ' << s.contact.kn_scaling << ' '
    << s.contact.gamma_n << ' ' << s.contact.gamma_t << ' ' << s.contact.mu << ' ' << s.contact.clamp << ' '
    << s.contact.onset_correction << ' ' << static_cast<int>(s.contact.torque_arm) << '\n'
    << s.enclosure.mass << ' ' << s.enclosure.side << ' ' << s.enclosure.height << ' ' << s.enclosure.spring << ' '
    << s.enclosure.dashpot << '\n'
    << s.drive.mode << ' ' << s.drive.amplitude << ' ' << s.drive.frequency << ' ' << s.world.gravity << '\n'
    << s.run.dt << ' ' << s.run.settle_energy << ' ' << s.run.settle_max_time << ' ' << s.run.tolerance << ' '
    << s.run.block_cycles << ' ' << s.run.max_cycles << ' ' << s.run.ledger << ' ' << s.run.threads << ' '
    << s.run.instruction_set << ' ' << s.run.max_steps;
  return o.str();
}

// The scene's dump, or "refused: " and the message.
template <class F>
std::string outcome(F&& f) {
  try {
    return dump(f());
  } catch (const pdem::damper::SceneError& e) {
    return std::string("refused: ") + e.what();
  }
}

std::vector<std::filesystem::path> files_in(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.is_regular_file()) out.push_back(entry.path());
  return out;
}

void expect_same(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_EQ(outcome([&] { return pdem::damper::parse_scene(text, file.string()); }),
            outcome([&] { return pdem::damper::load_scene(file.string()); }))
      << "for " << file;
}

TEST(ParseScene, AgreesWithLoadSceneOnTheRepositoryScenes) {
  const auto scenes = files_in(PDEM_SCENES_DIR);
  ASSERT_FALSE(scenes.empty());
  for (const auto& f : scenes) {
    expect_same(f);
    EXPECT_EQ(outcome([&] { return pdem::damper::load_scene(f.string()); }).rfind("refused", 0), std::string::npos)
        << f << " is refused";
  }
}

TEST(ParseScene, AgreesWithLoadSceneOnTheFuzzCorpus) {
  const auto seeds = files_in(PDEM_FUZZ_CORPUS_DIR);
  ASSERT_GE(seeds.size(), 20u);
  for (const auto& f : seeds) expect_same(f);
}

TEST(ParseScene, NamesTheSourceInItsMessages) {
  EXPECT_EQ(outcome([] { return pdem::damper::parse_scene("count = 5\n", "here.toml"); }),
            "refused: scene file here.toml: 'count' must be a section ([grains], [contact], [enclosure], [drive], "
            "[world], [run])");
  EXPECT_NE(outcome([] { return pdem::damper::parse_scene("[grains\n", "here.toml"); })
                .rfind("refused: scene file here.toml: ", 0),
            std::string::npos);
}

}  // namespace
