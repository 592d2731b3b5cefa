// SPDX-License-Identifier: BSD-3-Clause
// End to end: a camera session built headless from a recorded log (K adds a
// key frame), replayed in batch, exported to frames and video.
#include "BatchHarness.h"
#include "CameraCheck.h"

#include <glm/gtc/quaternion.hpp>

using namespace qvtest;

namespace {
// Three views of the sample, each added with K.
EventLogBuilder threeKeyframes() {
  EventLogBuilder log;
  log.key('k', 400, 300);
  log.drag("Left", 400, 300, 520, 300, 6).key('k', 400, 300);
  log.drag("Left", 400, 300, 400, 200, 5).drag("Right", 400, 300, 430, 320, 3).key('k', 400, 300);
  return log;
}

// The state after the first n K presses of threeKeyframes() (n = 1..3).
EventLogBuilder upToKeyframe(int n) {
  EventLogBuilder log;
  log.key('k', 400, 300);
  if (n >= 2) {
    log.drag("Left", 400, 300, 520, 300, 6).key('k', 400, 300);
  }
  if (n >= 3) {
    log.drag("Left", 400, 300, 400, 200, 5).drag("Right", 400, 300, 430, 320, 3).key('k', 400, 300);
  }
  return log;
}

RunResult run(const std::vector<std::string>& args) {
  std::vector<std::string> all = {"--batch", "--size", "320x240"};
  all.insert(all.end(), args.begin(), args.end());
  return runQuatview(all);
}

std::string makeSession(const TempDir& dir) {
  const std::string log = dir.file("make.log"), session = dir.file("orbit.json");
  writeText(log, threeKeyframes().text());
  const RunResult r = run({"--play-events", log, "--save-session", session});
  EXPECT_EQ(r.exitCode, 0) << r.out;
  return session;
}
} // namespace

TEST(BatchSession, KInALogAddsKeyframesOneSpacingApart) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const auto s = readJson(makeSession(dir));
  EXPECT_EQ(s["format"], "quatview-session");
  ASSERT_EQ(s["keyframes"].size(), 3u);
  EXPECT_EQ(s["keyframes"][0]["time"], 0.0);
  EXPECT_EQ(s["keyframes"][1]["time"], 1.0);
  EXPECT_EQ(s["keyframes"][2]["time"], 2.0);
}

TEST(BatchSession, ReplayAtEachKeyframeTimeEqualsTheKeyframe) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string session = makeSession(dir);
  for (int k = 1; k <= 3; ++k) {
    // The live state when K was pressed...
    const std::string log = dir.file("live.log"), live = dir.file("live.json"),
                      replay = dir.file("replay.json");
    writeText(log, upToKeyframe(k).text());
    ASSERT_EQ(run({"--play-events", log, "--dump-state", live}).exitCode, 0);
    // ...and the session replayed at that key frame's time.
    const RunResult r =
        run({"--session", session, "--time", std::to_string(k - 1), "--dump-state", replay});
    ASSERT_EQ(r.exitCode, 0) << r.out;
    const auto a = readJson(live), b = readJson(replay);
    for (const char* field : {"position", "focal_point", "view_up"}) {
      EXPECT_LT(glm::length(vec3(a["camera"][field]) - vec3(b["camera"][field])), 1e-9)
          << field << " at key " << k;
    }
    EXPECT_LT(rotationAngle(qrot(a), qrot(b)), 1e-9) << "key " << k;
  }
}

TEST(BatchSession, HalfwayBetweenLinearKeyframesIsTheSlerpMidpoint) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  auto s = readJson(makeSession(dir));
  for (auto& k : s["keyframes"]) {
    k["interpolation"] = "linear";
  }
  const std::string linear = dir.file("linear.json");
  writeText(linear, s.dump(2));
  const std::string mid = dir.file("mid.json");
  const RunResult r = run({"--session", linear, "--time", "0.5", "--dump-state", mid});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  auto q = [](const nlohmann::json& c) {
    return glm::dquat(c["q_rot"][3].get<double>(), c["q_rot"][0].get<double>(),
                      c["q_rot"][1].get<double>(), c["q_rot"][2].get<double>());
  };
  const glm::dquat q0 = q(s["keyframes"][0]["camera"]), q1 = q(s["keyframes"][1]["camera"]);
  const glm::dquat expected = glm::slerp(q0, q1, 0.5); // GLM's own slerp, independent of ours
  EXPECT_LT(rotationAngle(expected, qrot(readJson(mid))), 1e-9);
}

TEST(BatchSession, ExportedFramesAreCompleteAndDeterministic) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string session = makeSession(dir);
  const std::string a = dir.file("a"), b = dir.file("b");
  const RunResult ra = run({"--session", session, "--export-frames", a, "--fps", "5"});
  ASSERT_EQ(ra.exitCode, 0) << ra.out;
  EXPECT_NE(ra.out.find("frame 11/11"), std::string::npos) << ra.out; // 2 s at 5 fps, both ends
  ASSERT_EQ(run({"--session", session, "--export-frames", b, "--fps", "5"}).exitCode, 0);
  int frames = 0;
  for (const auto& entry : std::filesystem::directory_iterator(a)) {
    ++frames;
    const std::string other = (std::filesystem::path(b) / entry.path().filename()).string();
    EXPECT_EQ(readText(entry.path().string()), readText(other)) << entry.path();
  }
  EXPECT_EQ(frames, 11);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(a) / "frame_00010.png"));
  // Different times show different images.
  EXPECT_NE(readText(a + "/frame_00000.png"), readText(a + "/frame_00005.png"));
}

TEST(BatchSession, ExportsAnOggTheoraVideo) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string session = makeSession(dir);
  const std::string video = dir.file("orbit.ogv");
  const RunResult r = run({"--session", session, "--export-video", video, "--fps", "10"});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string bytes = readText(video);
  ASSERT_GT(bytes.size(), 1000u);
  EXPECT_EQ(bytes.substr(0, 4), "OggS");
  EXPECT_NE(bytes.find("theora"), std::string::npos);
}

TEST(BatchSession, OpeningASessionReopensItsMeshes) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string mesh = dir.file("box.off");
  writeText(mesh, "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
                  "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n");
  const std::string log = dir.file("k.log"), session = dir.file("sub/box-session.json");
  std::filesystem::create_directories(dir.file("sub"));
  writeText(log, EventLogBuilder().key('k', 100, 100).text());
  ASSERT_EQ(run({mesh, "--play-events", log, "--save-session", session}).exitCode, 0);
  const auto s = readJson(session);
  ASSERT_EQ(s["meshes"].size(), 1u);
  EXPECT_EQ(s["meshes"][0]["path"], "../box.off"); // relative to the session file
  const std::string state = dir.file("state.json");
  ASSERT_EQ(run({"--session", session, "--dump-state", state}).exitCode, 0);
  EXPECT_EQ(readJson(state)["objects"][0]["name"], "box");
}

TEST(BatchSession, MalformedSessionsAreRefusedNamingTheField) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  auto s = readJson(makeSession(dir));
  s["keyframes"][1]["camera"]["q_rot"] = "not a quaternion";
  const std::string bad = dir.file("bad.json");
  writeText(bad, s.dump());
  RunResult r = run({"--session", bad});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("bad.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("keyframes[1].camera.q_rot"), std::string::npos) << r.out;
  s["version"] = 99;
  writeText(bad, s.dump());
  r = run({"--session", bad});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("version"), std::string::npos) << r.out;
  r = run({"--export-frames", dir.file("x")});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("--session"), std::string::npos) << r.out;
}
