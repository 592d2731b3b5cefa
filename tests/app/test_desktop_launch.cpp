// SPDX-License-Identifier: BSD-3-Clause
// The window as the desktop starts it: the entry's `Exec=quatview %F` with a
// file manager's selection (meshes and a session file together).
#include "BatchHarness.h"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace qvtest;

namespace {

std::string execLine() {
  // The entry the build wrote (its MIME types from the format table).
  std::ifstream in(std::string(QUATVIEW_BINARY_DIR) + "/desktop/quatview.desktop");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("Exec=", 0) == 0) {
      return line.substr(5);
    }
  }
  return {};
}

// %F expanded as the desktop does: each file one argument.
std::vector<std::string> expand(const std::string& exec, const std::vector<std::string>& files) {
  std::vector<std::string> argv;
  std::istringstream words(exec);
  for (std::string w; words >> w;) {
    if (w == "%F") {
      argv.insert(argv.end(), files.begin(), files.end());
    } else {
      argv.push_back(w);
    }
  }
  return argv;
}

const char* kPyramid = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0.5 0.5 1\n"
                       "f 1 2 5\nf 2 3 5\nf 3 4 5\nf 4 1 5\nf 1 4 3 2\n";
const char* kBox = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                   "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

} // namespace

TEST(DesktopLaunch, ExecLineOpensTheMeshesAndTheSessionAFileManagerHandsOver) {
  QV_REQUIRE_DISPLAY();
  const std::string exec = execLine();
  ASSERT_EQ(exec, "quatview %F");
  TempDir dir;
  writeText(dir.file("pyramid.obj"), kPyramid);
  writeText(dir.file("box.off"), kBox);
  // A session of the box with two key frames, made in batch.
  const std::string log = dir.file("k.log"), session = dir.file("box-tour.json");
  writeText(log, EventLogBuilder()
                     .key('k', 100, 100)
                     .drag("Left", 100, 100, 160, 110, 4)
                     .key('k', 100, 100)
                     .text());
  ASSERT_EQ(runQuatview({"--batch", "--size", "200x150", dir.file("box.off"), "--play-events", log,
                         "--save-session", session})
                .exitCode,
            0);

  std::vector<std::string> argv = expand(exec, {dir.file("pyramid.obj"), session});
  ASSERT_EQ(argv.front(), "quatview");
  argv.erase(argv.begin()); // the binary under test stands for it
  const std::string state = dir.file("state.json");
  const RunResult r = runWindowUntilDumped(dir, argv, state);
  ASSERT_TRUE(std::filesystem::exists(state)) << "the window never wrote its state:\n" << r.out;
  const auto j = readJson(state);
  // The session's scene, then the mesh added to it (an unknown ".json" mesh
  // would have been refused with an error instead).
  ASSERT_EQ(j["objects"].size(), 2u) << j.dump(2);
  EXPECT_EQ(j["objects"][0]["name"], "box");
  EXPECT_EQ(j["objects"][1]["name"], "pyramid");
}

TEST(DesktopLaunch, TwoSessionsAtOnceAreRefusedNamingBoth) {
  TempDir dir;
  const RunResult r = runQuatview({"--batch", dir.file("a.json"), dir.file("b.qvsession")});
  EXPECT_EQ(r.exitCode, 2) << r.out;
  EXPECT_NE(r.out.find("one session at a time"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("b.qvsession"), std::string::npos) << r.out;
}
