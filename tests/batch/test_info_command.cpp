// SPDX-License-Identifier: BSD-3-Clause
// quatview --info as a function (batch/InfoCommand.h): one JSON object per
// file, nothing on stdout when any file fails, and the colour scale of the
// field a colouring names.
#include "MeshFiles.h"
#include "batch/InfoCommand.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sstream>

TEST(InfoCommand, InfoCommandWritesAnArrayPerFile) {
  qvtest::TempDir dir;
  const std::string a = dir.write("a.obj", qvtest::kCubeObj);
  const std::string b = dir.write("b.off", qvtest::kBowtieOff);
  std::ostringstream out, err;
  EXPECT_EQ(qv::runInfoCommand({a, b}, out, err), 0);
  EXPECT_EQ(err.str(), "");
  const auto j = nlohmann::json::parse(out.str());
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["file"], a);
  EXPECT_EQ(j[1]["non_manifold_vertices"], 1);
}

TEST(InfoCommand, InfoCommandReportsEachBadFileAndPrintsNoJson) {
  qvtest::TempDir dir;
  const std::string good = dir.write("good.obj", qvtest::kCubeObj);
  const std::string bad = dir.write("bad.off", "OFF\n-1 -1 0\n");
  const std::string missing = dir.file("missing.ply");
  std::ostringstream out, err;
  EXPECT_EQ(qv::runInfoCommand({good, bad, missing}, out, err), 1);
  EXPECT_EQ(out.str(), "");
  EXPECT_EQ(err.str(), "quatview: " + bad + ": header has a negative vertex count (-1)\n" +
                           "quatview: " + missing + ": no such file\n");
}

TEST(InfoCommand, InfoCommandWithoutFilesPrintsAnEmptyArray) {
  std::ostringstream out, err;
  EXPECT_EQ(qv::runInfoCommand({}, out, err), 0);
  EXPECT_EQ(out.str(), "[]\n");
}

TEST(InfoCommand, TheColouredFieldSaysWhichColourRangeItUses) {
  qvtest::TempDir dir;
  const std::string a = dir.write("a.obj", qvtest::kCubeObj);
  qv::Coloring c;
  c.array = "area";
  std::ostringstream out, err;
  ASSERT_EQ(qv::runInfoCommand({a}, out, err, c), 0) << err.str();
  const auto j = nlohmann::json::parse(out.str());
  const auto& arrays = j[0]["arrays"];
  ASSERT_EQ(arrays.size(), 1u);
  EXPECT_EQ(arrays[0]["name"], "area");
  EXPECT_TRUE(arrays[0]["computed"].get<bool>());
  const auto& scale = arrays[0]["color_scale"];
  EXPECT_EQ(scale["kind"], "full range");
  EXPECT_FALSE(scale["clipped_below"].get<bool>());
  ASSERT_TRUE(scale["range"].is_array());
  // A cube's faces all have area 1: one value, widened to put it mid-map.
  EXPECT_LT(scale["range"][0].get<double>(), 1.0);
  EXPECT_GT(scale["range"][1].get<double>(), 1.0);
}
