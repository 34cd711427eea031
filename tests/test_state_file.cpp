// SPDX-License-Identifier: MIT
// State files (--write-state, --state): extended XYZ that reads back to the
// same numbers (the heights, written above the floor, to a rounding), and
// malformed files refused with the line named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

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
    // Written above the floor and read back onto it: within a rounding of that sum.
    EXPECT_NEAR(a.position.z, b.position.z, 4e-16 * (std::abs(a.position.z) + std::abs(s.floor)));
    EXPECT_EQ(a.velocity.y, b.velocity.y);
    EXPECT_EQ(a.velocity.z, b.velocity.z);
    EXPECT_EQ(a.angular_velocity.x, b.angular_velocity.x);
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.mass, b.mass);
  }
}

// A driven state keeps the drive's frequency and phase and the floor's
// velocity (pdem run --continue); the file holds positions in the box's
// frame, from its floor, so that ASE and OVITO put them inside the cell.
TEST(StateFile, KeepsTheDriveAndWritesPositionsInTheBoxFrame) {
  GrainsState s;
  s.floor = 0.0123, s.floor_velocity = -0.75, s.time = 2.0, s.box = {0.03675, 0.03675, 0.12255};
  s.frequency = 15.125, s.drive_phase = -2.5;
  pdem::ParticleState g;
  g.position = {0.01, 0.02, 0.05};
  g.velocity = {0.5, -0.25, 1.0};
  g.mass = 1e-3;
  s.grains.push_back(g);
  const std::string text = pdem::damper::extended_xyz(s);
  EXPECT_NE(text.find("Origin=\"0 0 0\""), std::string::npos) << text;
  const std::string line = text.substr(text.rfind('\n', text.size() - 2) + 1);
  double x, y, z, vx, vy, vz, px, py, pz;
  ASSERT_EQ(
      std::sscanf(line.c_str(), "X %lf %lf %lf %lf %lf %lf %lf %lf %lf", &x, &y, &z, &vx, &vy, &vz, &px, &py, &pz), 9);
  EXPECT_DOUBLE_EQ(z, 0.05 - 0.0123);  // above the floor
  EXPECT_DOUBLE_EQ(pz, 1e-3 * 1.0);    // ASE's momenta, m v
  const std::string path = temporary_file(text);
  const GrainsState back = pdem::damper::read_extended_xyz(path);
  std::remove(path.c_str());
  EXPECT_DOUBLE_EQ(back.grains[0].position.z, 0.05);
  EXPECT_EQ(back.floor_velocity, -0.75);
  EXPECT_EQ(back.frequency, 15.125);
  EXPECT_EQ(back.drive_phase, -2.5);
  // A settled bed, never driven, has no drive.
  s.frequency = std::nan("");
  const std::string settled = temporary_file(pdem::damper::extended_xyz(s));
  EXPECT_TRUE(std::isnan(pdem::damper::read_extended_xyz(settled).frequency));
  std::remove(settled.c_str());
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
  const std::string box_frame =
      "Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:omega:R:3:radius:R:1:masses:R:1 Time=0 pdem_floor=0";
  expect_refused("1\n" + box_frame + "\n" + grain, "14 numbers");
  expect_refused("1\n" + box_frame + " pdem_frequency=15\n" + grain, "go together");
  expect_refused("1\n" + box_frame + " pdem_frequency=-1 pdem_drive_phase=0\n" + grain, "pdem_frequency must be in");
  expect_refused("1\n" + box_frame + " pdem_floor_velocity=1x\n" + grain, "pdem_floor_velocity must be");
}

}  // namespace
