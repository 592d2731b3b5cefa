// SPDX-License-Identifier: BSD-3-Clause
// The view options on the command line (view/ViewOptions.h, issue 28):
// --background, --grid and --projection reach a batch render, and a bad
// value is refused naming the option.
#include "BatchHarness.h"
#include "PngImage.h"

#include <filesystem>
#include <gtest/gtest.h>

using namespace qvtest;

namespace {

Png shot(const TempDir& dir, const std::string& tag, const std::vector<std::string>& extra) {
  const std::string png = dir.file(tag + ".png");
  std::vector<std::string> args = {"--batch", "--size", "200x150", "--screenshot", png};
  args.insert(args.end(), extra.begin(), extra.end());
  const RunResult r = runQuatview(args);
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return readPng(png);
}

bool isColor(const unsigned char* p, int r, int g, int b) {
  return p[0] == r && p[1] == g && p[2] == b;
}

int differing(const Png& a, const Png& b) {
  int n = 0;
  for (std::size_t i = 0; i + 2 < a.rgb.size() && i + 2 < b.rgb.size(); i += 3) {
    n += a.rgb[i] != b.rgb[i] || a.rgb[i + 1] != b.rgb[i + 1] || a.rgb[i + 2] != b.rgb[i + 2];
  }
  return n;
}

} // namespace

TEST(BatchViewOptions, BackgroundGridAndProjectionReachTheRender) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const Png plain = shot(dir, "plain", {});
  EXPECT_FALSE(isColor(plain.at(0, 0), 0, 0, 0)) << "the default is the gradient";
  const Png black = shot(dir, "black", {"--background", "black"});
  EXPECT_TRUE(isColor(black.at(0, 0), 0, 0, 0));
  EXPECT_TRUE(isColor(black.at(199, 149), 0, 0, 0)) << "one colour, top to bottom";
  const Png hex = shot(dir, "hex", {"--background", "#ff8000"});
  EXPECT_TRUE(isColor(hex.at(5, 140), 255, 128, 0));
  const Png triple = shot(dir, "triple", {"--background", "1,1,1"});
  EXPECT_TRUE(isColor(triple.at(5, 5), 255, 255, 255));
  // The grid adds lines under the knot: pixels change, the corners stay.
  const Png grid = shot(dir, "grid", {"--grid"});
  EXPECT_GT(differing(plain, grid), 200);
  EXPECT_EQ(std::vector<unsigned char>(grid.at(0, 149), grid.at(0, 149) + 3),
            std::vector<unsigned char>(plain.at(0, 149), plain.at(0, 149) + 3));

  const auto state = playAndDump(dir, EventLogBuilder(), "parallel", {"--projection", "parallel"});
  EXPECT_TRUE(state["camera"]["parallel"].get<bool>());
  EXPECT_FALSE(playAndDump(dir, EventLogBuilder(), "persp", {})["camera"]["parallel"].get<bool>());
}

TEST(BatchViewOptions, BadValuesAreRefusedNamingTheOption) {
  for (const auto& [args, word] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"--background", "purple-ish"}, "--background"},
           {{"--background", "1,2,3"}, "--background"},
           {{"--background", "#12345"}, "--background"},
           {{"--projection", "fisheye"}, "--projection"},
           {{"--feature-angle", "200"}, "--feature-angle"},
           {{"--feature-angle", "sharp"}, "--feature-angle"},
           {{"--edges", "some"}, "--edges"},
           {{"--point-size", "0"}, "--point-size"},
           {{"--point-size", "100"}, "--point-size"}}) {
    std::vector<std::string> all = {"--batch"};
    all.insert(all.end(), args.begin(), args.end());
    const RunResult r = runQuatview(all);
    EXPECT_EQ(r.exitCode, 2) << r.out;
    EXPECT_NE(r.out.find(word), std::string::npos) << r.out;
  }
}

// The window takes them from the command line too (its --screenshot, of the
// window's view, is written before its --dump-state).
TEST(BatchViewOptions, TheWindowTakesThemFromTheCommandLine) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string png = dir.file("window.png");
  const RunResult r = runWindowUntilDumped(
      dir, {"--size", "300x200", "--background", "white", "--grid", "--screenshot", png},
      dir.file("state.json"));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  ASSERT_TRUE(std::filesystem::exists(png)) << r.out;
  const Png p = readPng(png);
  EXPECT_TRUE(isColor(p.at(2, 2), 255, 255, 255));
  EXPECT_TRUE(isColor(p.at(p.w - 3, p.h - 3), 255, 255, 255));
}

// --feature-angle and --edges (issue 30): a cube seen from the front is one
// flat shade at the default 30 degrees, shaded across its face when smooth
// (180), outlined by its feature edges, and crossed by its diagonals with
// every edge drawn.
TEST(BatchViewOptions, FeatureAngleAndEdgesReachTheRender) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string cube = dir.file("cube.off");
  writeText(cube, "OFF\n8 12 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                  "3 0 2 3\n3 0 3 1\n3 4 5 7\n3 4 7 6\n3 0 1 5\n3 0 5 4\n"
                  "3 2 6 7\n3 2 7 3\n3 0 4 6\n3 0 6 2\n3 1 3 7\n3 1 7 5\n");
  const Png flat = shot(dir, "flat", {cube});
  const Png smooth = shot(dir, "smooth", {cube, "--feature-angle", "180"});
  const Png feature = shot(dir, "feature", {cube, "--edges", "feature"});
  const Png all = shot(dir, "all", {cube, "--edges", "all"});
  // The middle of the front face and a point near its corner.
  const unsigned char* mid = flat.at(100, 75);
  const unsigned char* corner = flat.at(100 + 20, 75 + 20);
  EXPECT_EQ(std::vector<unsigned char>(mid, mid + 3),
            std::vector<unsigned char>(corner, corner + 3))
      << "a flat face is one shade";
  EXPECT_GT(differing(flat, smooth), 1000) << "smooth normals bend across the face";
  EXPECT_GT(differing(flat, feature), 100) << "the feature edges outline the face";
  EXPECT_GT(differing(feature, all), 50) << "all edges add the diagonals";
}

// A point cloud (a PLY of vertices only) is drawn as points, and
// --point-size makes them bigger.
TEST(BatchViewOptions, PointCloudsAreDrawnAndPointSizeReachesTheRender) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  std::string cloud = "ply\nformat ascii 1.0\nelement vertex 25\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n";
  for (int j = 0; j < 5; ++j) {
    for (int i = 0; i < 5; ++i) {
      cloud += std::to_string(i) + " " + std::to_string(j) + " 0\n";
    }
  }
  writeText(dir.file("cloud.ply"), cloud);
  const Png small = shot(dir, "small", {dir.file("cloud.ply")});
  const Png big = shot(dir, "big", {dir.file("cloud.ply"), "--point-size", "12"});
  const Png background = shot(dir, "none", {dir.file("cloud.ply"), "--point-size", "1"});
  auto lit = [](const Png& p) {
    int n = 0;
    for (std::size_t i = 0; i + 2 < p.rgb.size(); i += 3) {
      n += p.rgb[i] > 150 && p.rgb[i + 1] > 150;
    }
    return n;
  };
  EXPECT_GE(lit(small), 25 * 2) << "25 lit points of 3 px";
  EXPECT_GT(lit(big), 6 * lit(small)) << "12 px points cover more";
  EXPECT_LT(lit(background), lit(small));
}
