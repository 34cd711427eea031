// SPDX-License-Identifier: MIT
// State files (--write-state, --state): extended XYZ that reads back to the
// same numbers, and malformed files refused with the line named.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <unistd.h>

#include "scene.hpp"
#include "state_file.hpp"

namespace {

using pdem::damper::GrainsState;

std::string temporary_file(const std::string& content) {
  char name[] = "/tmp/pdem-state-XXXXXX";
  const int fd = mkstemp(name);
  EXPECT_GE(fd, 0);
  ::close(fd);
  std::ofstream(name) << content;
  return name;
}

TEST(StateFile, ReadsBackTheSameNumbers) {
  GrainsState s;
  s.floor = -0.0012345678901234567, s.time = 1.0 / 3.0, s.box = {0.03675, 0.03675, 0.12255};
  for (int k = 0; k < 3; ++k) {
    pdem::ParticleState g;
    g.position = {0.01 + 0.1 / 3 * k, 0.02, 0.003 + k * 1e-17};
    g.velocity = {-1.0 / 7, 2.0 / 9, 1e-300};
    g.angular_velocity = {123.456789, -0.1, 3.0};
    g.radius = 0.003 * (1 + k), g.mass = 9.08e-4 / 3;
    s.grains.push_back(g);
  }
  const std::string path = temporary_file(pdem::damper::extended_xyz(s));
  const GrainsState back = pdem::damper::read_extended_xyz(path);
  std::remove(path.c_str());
  ASSERT_EQ(back.grains.size(), 3u);
  EXPECT_EQ(back.floor, s.floor);
  EXPECT_EQ(back.time, s.time);
  for (int k = 0; k < 3; ++k) {
    const auto &a = s.grains[k], &b = back.grains[k];
    EXPECT_EQ(a.position.x, b.position.x);
    EXPECT_EQ(a.position.z, b.position.z);
    EXPECT_EQ(a.velocity.y, b.velocity.y);
    EXPECT_EQ(a.velocity.z, b.velocity.z);
    EXPECT_EQ(a.angular_velocity.x, b.angular_velocity.x);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.mass, b.mass);
  }
}

void expect_refused(const std::string& content, const std::string& words) {
  const std::string path = temporary_file(content);
  try {
    pdem::damper::read_extended_xyz(path);
    ADD_FAILURE() << "accepted: " << content;
  } catch (const pdem::damper::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(StateFile, RefusesMalformedFiles) {
  const std::string header =
      "Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1:mass:R:1 Time=0 pdem_floor=0\n";
  const std::string grain = "G 0.01 0.01 0.01 0 0 0 0 0 0 0.003 0.000908\n";
  expect_refused("", "line 1: empty");
  expect_refused("two\n" + header, "line 1");
  expect_refused("1\nProperties=species:S:1:pos:R:3 pdem_floor=0\n" + grain, "line 2");
  expect_refused("2\n" + header + grain, "line 4: the file ends");
  expect_refused("1\n" + header + "G 0.01 0.01 nan 0 0 0 0 0 0 0.003 0.000908\n", "line 3");
  expect_refused("1\n" + header + "G 0.01 0.01 1e999 0 0 0 0 0 0 0.003 0.000908\n", "line 3");
  expect_refused("1\n" + header + "G 0.01 0.01 0.01 0 0 0 0 0 0 -0.003 0.000908\n", "radius and mass");
  expect_refused("1\n" + header + grain + grain, "more lines");
  expect_refused("1\n" + header + "G 0.01 0.01\n", "11 numbers");
}

}  // namespace
