// SPDX-License-Identifier: BSD-3-Clause
// End to end: the navigation modes (anchored, turntable, roll, key turns,
// zoom to the cursor, orbit sessions) from recorded logs played by
// `quatview --batch`, checked through the dumped state.
#include "BatchHarness.h"
#include "CameraCheck.h"

#include <random>

using namespace qvtest;

namespace {
constexpr int W = 800, H = 600;

// One press, a closed 200-pixel square, release: with `perSide` moves a side.
EventLogBuilder closedSquare(int perSide) {
  EventLogBuilder log;
  const int c[5][2] = {{300, 200}, {500, 200}, {500, 400}, {300, 400}, {300, 200}};
  log.event("LeftButtonPressEvent", c[0][0], c[0][1]);
  for (int s = 0; s < 4; ++s) {
    for (int i = 1; i <= perSide; ++i) {
      log.event("MouseMoveEvent", c[s][0] + (c[s + 1][0] - c[s][0]) * i / perSide,
                c[s][1] + (c[s + 1][1] - c[s][1]) * i / perSide);
    }
  }
  return log.event("LeftButtonReleaseEvent", c[4][0], c[4][1]);
}

glm::dvec3 right(const glm::dquat& q) {
  return q * glm::dvec3(1, 0, 0);
}
glm::dvec3 up(const glm::dquat& q) {
  return q * glm::dvec3(0, 1, 0);
}
} // namespace

TEST(NavigationModes, AnchoredClosedDragsReturnExactly) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const glm::dquat start = qrot(playAndDump(dir, EventLogBuilder(), "start"));
  for (int perSide : {1, 5, 50}) {
    const auto s = playAndDump(dir, closedSquare(perSide), "sq" + std::to_string(perSide),
                               {"--rotation", "anchored"});
    EXPECT_LT(rotationAngle(start, qrot(s)), 1e-9) << perSide << " moves a side";
  }
  // The reference's incremental trackball does not: the same square leaves
  // a net rotation (the issue measured about 42 degrees).
  const auto inc = playAndDump(dir, closedSquare(50), "incremental");
  EXPECT_GT(glm::degrees(rotationAngle(start, qrot(inc))), 10.0);
}

TEST(NavigationModes, AnchoredDragsDependOnlyOnTheirEnds) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder five, hundred;
  five.drag("Left", 250, 380, 610, 140, 5);
  hundred.drag("Left", 250, 380, 610, 140, 100);
  const auto a = playAndDump(dir, five, "five", {"--rotation", "anchored"});
  const auto b = playAndDump(dir, hundred, "hundred", {"--rotation", "anchored"});
  EXPECT_LT(rotationAngle(qrot(a), qrot(b)), 1e-9);
  EXPECT_GT(rotationAngle(glm::dquat(1, 0, 0, 0), qrot(a)), 0.5); // it did turn
  // The model point under the press is under the release point.
  const glm::dvec3 vPress = ballVector(250, 380, W, H), vNow = ballVector(610, 140, W, H);
  EXPECT_LT(glm::length(qrot(a) * vNow - vPress), 1e-9);
}

TEST(NavigationModes, TurntableKeepsTheStartsUpVerticalAndNeverFlips) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> px(20, W - 20), py(20, H - 20);
  // A tilted start (an incremental drag), then turntable drags from there:
  // the start's up is the view's up when the mode is chosen, here at start.
  const glm::dvec3 up0(0, 1, 0);
  for (int run = 0; run < 4; ++run) {
    EventLogBuilder log;
    for (int d = 0; d < 12; ++d) {
      log.drag("Left", px(rng), py(rng), px(rng), py(rng), 1 + d % 7);
    }
    log.drag("Left", 400, 20, 400, 590, 30).drag("Left", 400, 590, 400, 5, 30); // to both poles
    const auto s = playAndDump(dir, log, "tt" + std::to_string(run), {"--rotation", "turntable"});
    const glm::dquat q = qrot(s);
    EXPECT_LT(std::abs(glm::dot(right(q), up0)), 1e-9) << "run " << run;
    EXPECT_GT(glm::dot(up(q), up0), 0.0) << "flipped in run " << run;
    EXPECT_LT(std::abs(glm::dot(vec3(s["camera"]["view_up"]), glm::cross(up0, up(q)))), 1e-9);
  }
}

TEST(NavigationModes, AnArrowKeyTurnsExactlyTheStep) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  auto arrow = [](const std::string& sym, int modifiers) {
    EventLogBuilder log;
    log.event("KeyPressEvent", 400, 300, modifiers, 0, sym);
    return log.event("KeyReleaseEvent", 400, 300, modifiers, 0, sym);
  };
  for (const char* sym : {"Left", "Right", "Up", "Down"}) {
    const auto s = playAndDump(dir, arrow(sym, 0), sym);
    EXPECT_NEAR(glm::degrees(rotationAngle(glm::dquat(1, 0, 0, 0), qrot(s))), 15.0, 1e-9) << sym;
  }
  // Left turns as a drag to the left: the camera about +y.
  const glm::dquat left = qrot(playAndDump(dir, arrow("Left", 0), "left"));
  EXPECT_GT(left.y, 0.0);
  // Shift+Left rolls: about the view axis, and the step is settable.
  const auto roll = playAndDump(dir, arrow("Left", 1), "roll", {"--rotation-step", "7.5"});
  const glm::dquat r = qrot(roll);
  EXPECT_NEAR(glm::degrees(rotationAngle(glm::dquat(1, 0, 0, 0), r)), 7.5, 1e-9);
  EXPECT_NEAR(std::abs(glm::normalize(glm::dvec3(r.x, r.y, r.z)).z), 1.0, 1e-12);
  // Turntable: no roll, turns stay about the up axis.
  const auto tt = playAndDump(dir, arrow("Left", 1), "ttroll", {"--rotation", "turntable"});
  EXPECT_LT(rotationAngle(glm::dquat(1, 0, 0, 0), qrot(tt)), 1e-15);
}

TEST(NavigationModes, CtrlWheelKeepsThePointUnderTheCursorWhileGettingCloser) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const int x = 610, y = 170;
  const auto before = playAndDump(dir, EventLogBuilder(), "before");
  // The world point at L's depth under the cursor, before.
  const glm::dvec3 eye = vec3(before["camera"]["position"]);
  const glm::dvec3 focal = vec3(before["camera"]["focal_point"]);
  const glm::dvec3 vUp = vec3(before["camera"]["view_up"]);
  const glm::dvec3 back = glm::normalize(eye - focal), r = glm::cross(vUp, back);
  const double k = 2 * glm::length(eye - focal) *
                   std::tan(glm::radians(before["camera"]["view_angle"].get<double>()) / 2) / H;
  const glm::dvec3 p = focal + (x - W / 2.0) * k * r + (y - H / 2.0) * k * vUp;
  ASSERT_LT(glm::length(project(before, p) - glm::dvec2(x, y)), 1e-6);
  EventLogBuilder log;
  for (int i = 0; i < 6; ++i) {
    log.event("MouseWheelForwardEvent", x, y, 2); // 2: Ctrl
  }
  const auto after = playAndDump(dir, log, "after");
  EXPECT_LT(glm::length(project(after, p) - glm::dvec2(x, y)), 1.0);
  EXPECT_LT(glm::length(vec3(after["camera"]["position"]) - p), 0.8 * glm::length(eye - p));
  // The plain wheel zooms about the centre: the point drifts outwards.
  EventLogBuilder plain;
  for (int i = 0; i < 6; ++i) {
    plain.event("MouseWheelForwardEvent", x, y, 0);
  }
  const auto centred = playAndDump(dir, plain, "plain");
  EXPECT_GT(glm::length(project(centred, p) - glm::dvec2(x, y)), 50.0);
}

TEST(NavigationModes, AltDragRollsTheSceneWithTheCursor) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder log; // a quarter turn counter-clockwise about the centre
  log.event("LeftButtonPressEvent", 600, 300, 4);
  for (int i = 1; i <= 20; ++i) {
    const double a = glm::radians(90.0) * i / 20;
    log.event("MouseMoveEvent", 400 + int(std::lround(200 * std::cos(a))),
              300 + int(std::lround(200 * std::sin(a))), 4);
  }
  log.event("LeftButtonReleaseEvent", 400, 500, 4);
  const auto s = playAndDump(dir, log, "roll");
  const glm::dquat q = qrot(s);
  EXPECT_NEAR(glm::degrees(rotationAngle(glm::dquat(1, 0, 0, 0), q)), 90.0, 1e-9);
  EXPECT_LT(q.z, 0.0); // the camera turns clockwise, the scene counter-clockwise
}

TEST(NavigationModes, OrbitTurnsAboutTheStartsUpAtConstantSpeed) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder tilt; // a start that is not axis aligned
  tilt.drag("Left", 400, 300, 470, 240, 4);
  const auto start = playAndDump(dir, tilt, "start");
  const glm::dvec3 up0 = vec3(start["camera"]["view_up"]);
  for (const auto& [t, deg] : {std::pair{0.5, 22.5}, {2.0, 90.0}, {4.0, 180.0}, {7.0, 315.0}}) {
    const std::string tag = "orbit" + std::to_string(t);
    const auto s = playAndDump(dir, tilt, tag, {"--orbit", "8", "--time", std::to_string(t)});
    const glm::dquat d = qrot(s) * glm::conjugate(qrot(start)); // the world rotation applied
    EXPECT_NEAR(glm::degrees(rotationAngle(glm::dquat(1, 0, 0, 0), d)), deg > 180 ? 360 - deg : deg,
                1e-6)
        << "t = " << t;
    EXPECT_LT(glm::length(glm::cross(glm::normalize(glm::dvec3(d.x, d.y, d.z)), up0)), 1e-9);
    EXPECT_LT(glm::length(vec3(s["camera"]["view_up"]) - up0), 1e-9) << "t = " << t;
    // The eye stays at its distance from L.
    EXPECT_NEAR(
        glm::length(vec3(s["camera"]["position"]) - vec3(s["camera"]["focal_point"])),
        glm::length(vec3(start["camera"]["position"]) - vec3(start["camera"]["focal_point"])),
        1e-9);
  }
}

TEST(NavigationModes, OrbitSavesAClosedSessionAndRendersAVideo) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string session = dir.file("orbit.json"), video = dir.file("orbit.ogv");
  const RunResult r =
      runQuatview({"--batch", "--size", "160x120", "--orbit", "2", "--orbit-turns", "2", "--fps",
                   "10", "--save-session", session, "--export-video", video});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto j = readJson(session);
  EXPECT_EQ(j["closed"], true);
  EXPECT_EQ(j["cycle"], "repeat");
  EXPECT_EQ(j["keyframes"].size(), 8u); // a quarter turn each
  EXPECT_GT(std::filesystem::file_size(video), 1000u);
  const std::string head = readText(video).substr(0, 4);
  EXPECT_EQ(head, "OggS");
  // Refused: with --session, a bad axis, no turns.
  EXPECT_EQ(runQuatview({"--batch", "--orbit", "2", "--session", session}).exitCode, 2);
  const RunResult axis = runQuatview({"--batch", "--orbit", "2", "--orbit-axis", "w"});
  EXPECT_EQ(axis.exitCode, 2);
  EXPECT_NE(axis.out.find("--orbit-axis"), std::string::npos) << axis.out;
  EXPECT_EQ(runQuatview({"--batch", "--orbit", "2", "--orbit-turns", "0"}).exitCode, 2);
  EXPECT_EQ(runQuatview({"--batch", "--rotation", "arcball"}).exitCode, 2);
}

TEST(NavigationModes, ObjectModeUsesTheSameRotationMode) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string box = dir.file("box.off");
  writeText(box, "OFF\n8 6 0\n-1 -1 -1\n1 -1 -1\n-1 1 -1\n1 1 -1\n-1 -1 1\n1 -1 1\n-1 1 1\n1 1 1\n"
                 "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n");
  auto matrixMoved = [&](const std::string& mode) {
    EventLogBuilder log = closedSquare(20);
    EventLogBuilder picked;
    picked.key('p', 400, 300);
    // The pick, then the square, as one log.
    const std::string text = picked.text() + log.text().substr(log.text().find('\n') + 1);
    const std::string logPath = dir.file(mode + ".log"), state = dir.file(mode + ".json");
    writeText(logPath, text);
    const RunResult r = runQuatview({"--batch", "--size", "800x600", box, "--play-events", logPath,
                                     "--dump-state", state, "--rotation", mode});
    EXPECT_EQ(r.exitCode, 0) << r.out;
    const auto s = readJson(state);
    EXPECT_EQ(s["mode"], "object") << mode;
    double d = 0;
    for (int i = 0; i < 16; ++i) {
      d = std::max(d, std::abs(s["objects"][0]["matrix"][i].get<double>() - (i % 5 == 0 ? 1 : 0)));
    }
    return d;
  };
  EXPECT_LT(matrixMoved("anchored"), 1e-9) << "a closed anchored drag moved the object";
  EXPECT_GT(matrixMoved("incremental"), 0.05) << "the incremental drag should leave a turn";
}

TEST(NavigationModes, TurntableTakesARolledViewsUpAsItsAxis) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  // A session whose view is rolled 15 degrees (Shift+Left, then K).
  const std::string session = dir.file("rolled.json"), log = dir.file("roll.log");
  EventLogBuilder roll;
  roll.event("KeyPressEvent", 400, 300, 1, 0, "Left")
      .event("KeyReleaseEvent", 400, 300, 1, 0, "Left");
  roll.key('k', 400, 300);
  writeText(log, roll.text());
  ASSERT_EQ(runQuatview({"--batch", "--play-events", log, "--save-session", session}).exitCode, 0);
  const auto start = playAndDump(dir, EventLogBuilder(), "start", {"--session", session});
  const glm::dvec3 up0 = vec3(start["camera"]["view_up"]);
  ASSERT_GT(std::abs(up0.x), 0.2) << "the session's view is not rolled";
  // Turntable drags from that view keep its up vertical, not the world's y.
  EventLogBuilder drags;
  drags.drag("Left", 300, 300, 520, 380, 6).drag("Left", 400, 200, 380, 420, 6);
  const auto s = playAndDump(dir, drags, "tt", {"--session", session, "--rotation", "turntable"});
  EXPECT_LT(std::abs(glm::dot(right(qrot(s)), up0)), 1e-9);
  EXPECT_GT(rotationAngle(qrot(start), qrot(s)), 0.2);
}

TEST(NavigationModes, RenderingASessionNeedsBatch) {
  const RunResult r = runQuatview({"--orbit", "2", "--export-video", "x.ogv"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.out.find("work with --batch"), std::string::npos) << r.out;
}
