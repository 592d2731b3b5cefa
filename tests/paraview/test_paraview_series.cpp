// SPDX-License-Identifier: BSD-3-Clause
// A session over a time series handed to ParaView (issue 31): the script
// reads the same series (the .pvd itself; numbered files as a .series of
// the same steps) and shows at each frame the step quatview shows, in the
// same colours: the centre of every frame agrees with quatview's frame.
#include "ParaViewHarness.h"
#include "SeriesFixture.h"

#include <gtest/gtest.h>

using namespace qvpv;

namespace {

const std::vector<double> kTimes = {0.0, 1.0, 2.0, 3.0};

// Quatview's frames and ParaView's of `session`, centre pixel by centre pixel.
void compareFrames(const TempDir& dir, const std::string& session, const std::string& tag) {
  const std::string out = dir.file("export-" + tag), mine = dir.file("mine-" + tag);
  auto q =
      qvtest::runQuatview({"--export-paraview", out, session, "--size", "200x150", "--fps", "1"});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  q = qvtest::runQuatview({"--batch", "--session", session, "--size", "200x150", "--fps", "1",
                           "--export-frames", mine});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  const auto r = runPvbatch("", {}, (fs::path(out) / qv::kParaViewScriptName).string(), {});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);
  double worst = 0.0;
  int spread = 0;
  std::array<int, 3> firstColour{};
  for (int i = 0; i < 5; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", i);
    const Image a = readPng((fs::path(mine) / name).string());
    const Image b = readPng((fs::path(out) / "frames" / name).string());
    ASSERT_EQ(a.width, b.width);
    // The silhouettes: a pixel is the sheet's when it differs from its row's
    // first pixel (the background there).
    int silhouette = 0;
    for (int y = 0; y < a.height; ++y) {
      for (int x = 0; x < a.width; ++x) {
        const auto on = [&](const Image& im) {
          const unsigned char* p = im.at(x, y);
          const unsigned char* bg = im.at(0, y);
          return std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 6;
        };
        silhouette += on(a) != on(b) ? 1 : 0;
      }
    }
    EXPECT_LE(silhouette, a.width * a.height / 100) << name << ": the silhouettes differ";
    const unsigned char* pa = a.at(a.width / 2, a.height / 2);
    const unsigned char* pb = b.at(b.width / 2, b.height / 2);
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::fabs(double(pa[c]) - double(pb[c])));
    }
    if (i == 0) {
      firstColour = {pa[0], pa[1], pa[2]};
    }
    spread = std::max(spread, std::abs(pa[0] - firstColour[0]) + std::abs(pa[1] - firstColour[1]) +
                                  std::abs(pa[2] - firstColour[2]));
  }
  std::printf("[paraview] series (%s): largest channel difference at the frames' centres "
              "%.0f/255, colour change over the run %d\n",
              tag.c_str(), worst, spread);
  EXPECT_GT(spread, 60) << "the frames must show different steps";
  EXPECT_LE(worst, 12.0) << "ParaView shows another step, or other colours";
}

} // namespace

TEST(ParaViewExport, ASeriesSessionShowsQuatviewsStepAtEveryFrame) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  const auto files = qvtest::writeNumbered(dir.path().string(), kTimes);
  std::vector<std::string> names;
  for (const auto& f : files) {
    names.push_back(fs::path(f).filename().string());
  }
  qvtest::writeFile(dir.file("run.pvd"), qvtest::pvdText(names, kTimes));
  for (const auto& [tag, input] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"pvd", {dir.file("run.pvd")}}, {"numbered", {"--series", files[0]}}}) {
    const std::string session = dir.file(tag + ".json");
    std::vector<std::string> args = {"--batch", "--orbit",        "4",    "--orbit-axis",
                                     "z",       "--color-by",     "temp", "--range",
                                     "0,3",     "--save-session", session};
    args.insert(args.end(), input.begin(), input.end());
    const auto q = qvtest::runQuatview(args);
    ASSERT_EQ(q.exitCode, 0) << q.out;
    compareFrames(dir, session, tag);
  }
}
