// SPDX-License-Identifier: BSD-3-Clause
// Image tests: renders of a few interactions against baselines in the repo.
#include "BatchHarness.h"
#include "ImageCompare.h"

using namespace qvtest;

namespace {
std::string render(const TempDir& dir, const std::string& name, const EventLogBuilder& log) {
  const std::string logPath = dir.file(name + ".log"), png = dir.file(name + ".png");
  writeText(logPath, log.text());
  const RunResult r =
      runQuatview({"--batch", "--size", "400x300", "--play-events", logPath, "--screenshot", png});
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return png;
}
} // namespace

TEST(Images, SampleAtStart) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EXPECT_TRUE(matchesBaseline(render(dir, "sample_start", EventLogBuilder()), "sample_start"));
}

TEST(Images, SampleAfterRotateDrag) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder log;
  log.drag("Left", 200, 150, 260, 200, 6);
  EXPECT_TRUE(matchesBaseline(render(dir, "sample_rotated", log), "sample_rotated"));
}

TEST(Images, SampleIsometricPannedAndZoomed) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder log;
  log.key('i', 200, 150)
      .drag("Right", 200, 150, 240, 170, 4)
      .event("MouseWheelForwardEvent", 200, 150);
  EXPECT_TRUE(matchesBaseline(render(dir, "sample_iso", log), "sample_iso"));
}

TEST(Images, DifferentViewsDoNotMatch) {
  QV_REQUIRE_DISPLAY();
  // The comparison itself must be able to fail.
  TempDir dir;
  EventLogBuilder log;
  log.key('x', 200, 150);
  const std::string png = render(dir, "side", log);
  if (std::getenv("QUATVIEW_UPDATE_BASELINES")) {
    GTEST_SKIP() << "updating baselines";
  }
  EXPECT_FALSE(matchesBaseline(png, "sample_start"));
}
