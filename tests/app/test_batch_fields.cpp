// SPDX-License-Identifier: BSD-3-Clause
// End to end (issue 15): a mesh coloured by a field through the real
// executable: --color-by with its options, the colours the frame shows at the
// field's ends, flat cell colours, NaN, fixed and log ranges, the errors a
// user gets, the colouring kept in a session, and --info's arrays.
#include "BatchHarness.h"
#include "PngImage.h"
#include "RampMesh.h"

#include <cmath>
#include <gtest/gtest.h>

using namespace qvtest;

namespace {
constexpr int W = 800, H = 600;

// The first and last mesh pixels of the middle row, a few pixels in.
struct Ends {
  const unsigned char* left;
  const unsigned char* right;
};
Ends rowEnds(const Png& img, int y, int inset = 3) {
  int first = -1, last = -1;
  for (int x = 0; x < img.w * 3 / 4; ++x) { // the colour bar sits on the right
    if (isMesh(img, x, y)) {
      first = first < 0 ? x : first;
      last = x;
    }
  }
  EXPECT_GT(last - first, 100) << "no square in the middle row";
  return {img.at(first + inset, y), img.at(last - inset, y)};
}

// Within `tol` of an RGB colour given in [0,1].
void expectColor(const unsigned char* px, double r, double g, double b, double tol,
                 const char* what) {
  EXPECT_NEAR(px[0], 255 * r, tol) << what;
  EXPECT_NEAR(px[1], 255 * g, tol) << what;
  EXPECT_NEAR(px[2], 255 * b, tol) << what;
}

// viridis(0), viridis(1) and their neighbours 3 pixels in (t = 0.011 there).
constexpr double kViridis0[3] = {0.267004, 0.004874, 0.329415};
constexpr double kViridis1[3] = {0.993248, 0.906157, 0.143936};

struct Ramp {
  TempDir dir;
  std::string mesh = dir.file("ramp.ply");
  Ramp(bool nan = false) { writeText(mesh, rampPly({20, true, nan})); }
  Png shot(std::vector<std::string> extra, const std::string& name = "shot.png") {
    std::vector<std::string> args = {"--batch", mesh,           "--size",
                                     "800x600", "--screenshot", dir.file(name)};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = runQuatview(args);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    return readPng(dir.file(name));
  }
};

TEST(BatchFields, ALinearFieldShowsTheColormapsEndColoursAtItsEnds) {
  Ramp ramp;
  const Png img = ramp.shot({"--color-by", "t"});
  ASSERT_EQ(img.w, W);
  const Ends e = rowEnds(img, H / 2);
  // 3 pixels in from each edge t is about 0.01 from the end: within 8/255.
  expectColor(e.left, kViridis0[0], kViridis0[1], kViridis0[2], 8, "left end: viridis(0)");
  expectColor(e.right, kViridis1[0], kViridis1[1], kViridis1[2], 8, "right end: viridis(1)");

  const Png grey = ramp.shot({"--color-by", "t", "--colormap", "grey"}, "grey.png");
  const Ends g = rowEnds(grey, H / 2);
  expectColor(g.left, 0, 0, 0, 8, "grey left: black");
  expectColor(g.right, 1, 1, 1, 8, "grey right: white");
  // In between, the grey rises across the square.
  const int mid = W / 2;
  EXPECT_NEAR(grey.at(mid, H / 2)[0], 128, 14);
}

TEST(BatchFields, AFixedRangeClampsAndALogScaleBendsTheRamp) {
  Ramp ramp;
  // Range [0.25, 0.75]: the outer quarters take the end colours.
  const Png img = ramp.shot({"--color-by", "t", "--colormap", "grey", "--range", "0.25,0.75"});
  const Ends e = rowEnds(img, H / 2, 20);
  expectColor(e.left, 0, 0, 0, 6, "below the range: the low end");
  expectColor(e.right, 1, 1, 1, 6, "above the range: the high end");
  // Log over [0.1, 1]: the middle (t = 0.5) sits at log10(5)/1 = 0.70 of the way.
  const Png log =
      ramp.shot({"--color-by", "t", "--colormap", "grey", "--range", "0.1,1", "--log"}, "log.png");
  EXPECT_NEAR(log.at(W / 2, H / 2)[0], 255 * std::log10(0.5 / 0.1), 14);
}

TEST(BatchFields, CellFieldsAreFlatAndNanHasItsOwnColour) {
  Ramp ramp(true);
  const Png cells = ramp.shot({"--color-by", "side", "--colormap", "grey"});
  const Ends e = rowEnds(cells, H / 4);
  expectColor(e.left, 0, 0, 0, 6, "side 0");
  expectColor(e.right, 1, 1, 1, 6, "side 1");
  // Flat: the whole left half is one grey, not a ramp.
  EXPECT_EQ(cells.at(W / 2 - 60, H / 4)[0], e.left[0]);

  const RunResult r = runQuatview(
      {"--batch", ramp.mesh, "--color-by", "t", "--screenshot", ramp.dir.file("nan.png")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("NaN or infinite"), std::string::npos) << r.out; // the warning
  const Png nan = readPng(ramp.dir.file("nan.png"));
  // The NaN vertex is at the square's centre: magenta around it.
  int magenta = 0;
  for (int y = H / 2 - 12; y <= H / 2 + 12; ++y) {
    for (int x = W / 2 - 12; x <= W / 2 + 12; ++x) {
      const unsigned char* p = nan.at(x, y);
      magenta += (p[0] > 200 && p[1] < 60 && p[2] > 200) ? 1 : 0;
    }
  }
  EXPECT_GT(magenta, 0) << "no NaN colour at the NaN vertex";
}

TEST(BatchFields, BadColouringOptionsSayWhatIsWrong) {
  Ramp ramp;
  RunResult r = runQuatview(
      {"--batch", ramp.mesh, "--color-by", "pressure", "--screenshot", ramp.dir.file("x.png")});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("ramp.ply"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no array 'pressure'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("its arrays: t, side"), std::string::npos) << r.out;
  r = runQuatview({"--batch", ramp.mesh, "--color-by", "t", "--colormap", "jet"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("unknown colormap 'jet'"), std::string::npos) << r.out;
  r = runQuatview({"--batch", ramp.mesh, "--color-by", "t", "--range", "1,0"});
  EXPECT_NE(r.out.find("the first smaller"), std::string::npos) << r.out;
  r = runQuatview({"--batch", ramp.mesh, "--color-by", "t", "--range", "0,1", "--log"});
  EXPECT_NE(r.out.find("log scale needs a range above zero"), std::string::npos) << r.out;
  r = runQuatview({"--batch", ramp.mesh, "--colormap", "grey"});
  EXPECT_NE(r.out.find("--colormap needs --color-by"), std::string::npos) << r.out;
  r = runQuatview({"--batch", ramp.mesh, "--color-by", "t", "--component", "2"});
  EXPECT_NE(r.out.find("no component 2"), std::string::npos) << r.out;
}

TEST(BatchFields, TheColouringIsSavedInTheSessionAndReplayed) {
  Ramp ramp;
  const std::string session = ramp.dir.file("s.json");
  const Png first = ramp.shot({"--color-by", "t", "--colormap", "coolwarm", "--range", "0,2",
                               "--scalar-bar", "--save-session", session});
  const nlohmann::json j = readJson(session);
  const nlohmann::json& c = j["meshes"][0]["coloring"];
  EXPECT_EQ(c["array"], "t");
  EXPECT_EQ(c["colormap"], "coolwarm");
  EXPECT_EQ(c["range"], nlohmann::json::array({0.0, 2.0}));
  EXPECT_EQ(c["scalar_bar"], true);
  // The session alone draws the same frame.
  const RunResult r =
      runQuatview({"--batch", "--session", session, "--size", "800x600", "--screenshot",
                   ramp.dir.file("again.png"), "--dump-state", ramp.dir.file("state.json")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const Png again = readPng(ramp.dir.file("again.png"));
  EXPECT_EQ(first.rgb, again.rgb);
  const nlohmann::json state = readJson(ramp.dir.file("state.json"));
  EXPECT_EQ(state["objects"][0]["coloring"]["drawn_range"], nlohmann::json::array({0.0, 2.0}));
  EXPECT_EQ(state["objects"][0]["coloring"]["association"], "point");
}

TEST(BatchFields, InfoListsTheArraysAndAComputedField) {
  Ramp ramp;
  const RunResult r = runQuatview({"--info", ramp.mesh, "--color-by", "triangle-quality"});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const nlohmann::json& arrays = j[0]["arrays"];
  ASSERT_EQ(arrays.size(), 3u);
  EXPECT_EQ(arrays[0]["name"], "t");
  EXPECT_EQ(arrays[0]["association"], "point");
  EXPECT_EQ(arrays[0]["range"], nlohmann::json::array({0.0, 1.0}));
  EXPECT_NEAR(arrays[0]["mean"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(arrays[1]["name"], "side");
  EXPECT_EQ(arrays[1]["association"], "cell");
  EXPECT_EQ(arrays[2]["name"], "triangle-quality");
  EXPECT_EQ(arrays[2]["computed"], true);
  // Right isosceles triangles: 2r/R = 2(sqrt 2 - 1) for every face.
  EXPECT_NEAR(arrays[2]["range"][0].get<double>(), 2 * (std::sqrt(2.0) - 1), 1e-4);
  EXPECT_NEAR(arrays[2]["range"][1].get<double>(), 2 * (std::sqrt(2.0) - 1), 1e-4);
}

} // namespace
