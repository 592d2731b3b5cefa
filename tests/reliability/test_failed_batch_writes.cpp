// SPDX-License-Identifier: BSD-3-Clause
// The real executable's outputs: `quatview --batch --screenshot X
// --dump-state Y` into a full or read-only folder must exit 1 with a
// `quatview: ...` line naming the file, and leave the old file byte for byte.
#include "BatchHarness.h"
#include "FailingFolder.h"

#include <gtest/gtest.h>

namespace {
using qvtest::fileBytes;
using qvtest::namesIn;
using qvtest::putBytes;
using qvtest::runQuatview;
using qvtest::SmallTmpfs;

const std::string kOldShot = "old screenshot: not a PNG, but it must survive byte for byte\n";
const std::string kOldState = "{\"old\": \"state dump\"}\n";

std::vector<std::string> batchArgs(const std::string& shot, const std::string& state) {
  return {"--batch", "--size", "320x240", "--screenshot", shot, "--dump-state", state};
}

// The line quatview printed about `path`, or a failure.
::testing::AssertionResult reportsFailureFor(const qvtest::RunResult& r, const std::string& path) {
  if (r.exitCode != 1) {
    return ::testing::AssertionFailure() << "exit code " << r.exitCode << ", output:\n" << r.out;
  }
  const std::size_t at = r.out.find("quatview: " + path);
  if (at == std::string::npos) {
    return ::testing::AssertionFailure() << "no 'quatview: " << path << "...' line in:\n" << r.out;
  }
  std::cout << "[          ] " << r.out.substr(at, r.out.find('\n', at) - at) << "\n";
  return ::testing::AssertionSuccess();
}

bool isPng(const std::string& bytes) {
  return bytes.size() > 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

TEST(FailedBatchWrites, ScreenshotOnFullDisk) {
  QV_REQUIRE_DISPLAY();
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "full", 128);
  QV_REQUIRE_MOUNT(disk);
  const std::string shot = disk.file("shot.png");
  const std::string state = tmp.file("state.json");
  putBytes(shot, kOldShot);
  ASSERT_TRUE(disk.fill());

  const auto r = runQuatview(batchArgs(shot, state));
  EXPECT_TRUE(reportsFailureFor(r, shot));
  EXPECT_TRUE(qvtest::holdsExactly(shot, kOldShot));
  EXPECT_EQ(namesIn(disk.path()), (std::vector<std::string>{"filler", "shot.png"}));
}

TEST(FailedBatchWrites, StateDumpOnFullDisk) {
  QV_REQUIRE_DISPLAY();
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "full", 128);
  QV_REQUIRE_MOUNT(disk);
  const std::string shot = tmp.file("shot.png");
  const std::string state = disk.file("state.json");
  putBytes(state, kOldState);
  ASSERT_TRUE(disk.fill());

  const auto r = runQuatview(batchArgs(shot, state));
  EXPECT_TRUE(reportsFailureFor(r, state));
  EXPECT_TRUE(qvtest::holdsExactly(state, kOldState));
  EXPECT_EQ(namesIn(disk.path()), (std::vector<std::string>{"filler", "state.json"}));
  EXPECT_TRUE(isPng(fileBytes(shot))) << "the screenshot, written first, should be complete";
}

TEST(FailedBatchWrites, ReadOnlyFolder) {
  QV_REQUIRE_DISPLAY();
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "readonly", 128);
  QV_REQUIRE_MOUNT(disk);
  const std::string shot = disk.file("shot.png");
  const std::string state = disk.file("state.json");
  putBytes(shot, kOldShot);
  putBytes(state, kOldState);
  ASSERT_TRUE(disk.remountReadOnly());

  // The screenshot fails first and stops the run.
  const auto r = runQuatview(batchArgs(shot, state));
  EXPECT_TRUE(reportsFailureFor(r, shot));
  EXPECT_TRUE(qvtest::holdsExactly(shot, kOldShot));
  EXPECT_TRUE(qvtest::holdsExactly(state, kOldState));

  // With the screenshot elsewhere, the state dump fails the same way.
  const std::string elsewhere = tmp.file("shot.png");
  const auto r2 = runQuatview(batchArgs(elsewhere, state));
  EXPECT_TRUE(reportsFailureFor(r2, state));
  EXPECT_TRUE(qvtest::holdsExactly(state, kOldState));
  EXPECT_TRUE(isPng(fileBytes(elsewhere)));
  EXPECT_EQ(namesIn(disk.path()), (std::vector<std::string>{"shot.png", "state.json"}));
}

// The control: with room, the same command replaces both old files.
TEST(FailedBatchWrites, WritesSucceedWithRoom) {
  QV_REQUIRE_DISPLAY();
  qvtest::TempDir tmp;
  SmallTmpfs disk(tmp.path() / "roomy", 4096);
  QV_REQUIRE_MOUNT(disk);
  const std::string shot = disk.file("shot.png");
  const std::string state = disk.file("state.json");
  putBytes(shot, kOldShot);
  putBytes(state, kOldState);

  const auto r = runQuatview(batchArgs(shot, state));
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_TRUE(isPng(fileBytes(shot)));
  EXPECT_TRUE(qvtest::readJson(state).contains("camera"));
  EXPECT_EQ(namesIn(disk.path()), (std::vector<std::string>{"shot.png", "state.json"}));
}

} // namespace
