// SPDX-License-Identifier: BSD-3-Clause
// End to end: recorded interaction logs played by `quatview --batch`, checked
// through the dumped state. These drive the real executable, VTK included.
#include "BatchHarness.h"
#include "CameraCheck.h"
#include "KeyBindings.h"

using namespace qvtest;

namespace {
constexpr int W = 800, H = 600;
} // namespace

TEST(BatchTrackball, InitialStateIsIdentityLookingDownMinusZ) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const auto s = playAndDump(dir, EventLogBuilder(), "initial");
  EXPECT_EQ(s["mode"], "camera");
  EXPECT_TRUE(s["selected"].is_null());
  EXPECT_EQ(s["view_size"][0], W);
  EXPECT_EQ(s["view_size"][1], H);
  EXPECT_NEAR(qrot(s).w, 1.0, 1e-15);
  const auto dir3 =
      glm::normalize(vec3(s["camera"]["position"]) - vec3(s["camera"]["focal_point"]));
  EXPECT_NEAR(dir3.z, 1.0, 1e-12);
  ASSERT_EQ(s["objects"].size(), 1u);
  EXPECT_EQ(s["objects"][0]["name"], "trefoil");
  EXPECT_EQ(s["objects"][0]["matrix"].size(), 16u);
}

TEST(BatchTrackball, HorizontalDragThroughCentreRotatesAboutViewUpByBallAngle) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder log;
  log.drag("Left", 400, 300, 560, 300, 8);
  const auto s = playAndDump(dir, log, "drag");
  const glm::dquat q = qrot(s);
  const double expected = angleBetween(ballVector(400, 300, W, H), ballVector(560, 300, W, H));
  ASSERT_GT(expected, 0.5); // the drag is large enough to mean something
  EXPECT_NEAR(rotationAngle(glm::dquat(1, 0, 0, 0), q), expected, 1e-9);
  // The axis is the initial view-up (y); a drag to the right turns the
  // camera about -y, so the model follows the cursor.
  const glm::dvec3 axis = glm::normalize(glm::dvec3(q.x, q.y, q.z));
  EXPECT_NEAR(axis.y, -1.0, 1e-9);
  const auto up = vec3(s["camera"]["view_up"]);
  EXPECT_NEAR(up.y, 1.0, 1e-9);
}

TEST(BatchTrackball, DragCarriesThePointUnderTheCursor) {
  QV_REQUIRE_DISPLAY();
  // Grab feel: the ball point seen at A before the drag is seen at B after.
  TempDir dir;
  const auto before = playAndDump(dir, EventLogBuilder(), "before");
  EventLogBuilder log;
  log.drag("Left", 430, 320, 470, 250, 1);
  const auto after = playAndDump(dir, log, "after");
  const glm::dvec3 vA = ballVector(430, 320, W, H), vB = ballVector(470, 250, W, H);
  // World direction of vA before, through the camera basis q_rot.
  const glm::dvec3 worldA = qrot(before) * vA;
  const glm::dvec3 seenAfter = glm::conjugate(qrot(after)) * worldA;
  EXPECT_NEAR(glm::length(seenAfter - vB), 0.0, 1e-9);
}

TEST(BatchTrackball, PanKeepsThePointAtTheDepthOfLUnderTheCursor) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const auto before = playAndDump(dir, EventLogBuilder(), "before");
  const glm::dvec3 L = vec3(before["camera"]["focal_point"]);
  const glm::dvec2 start = project(before, L);
  EXPECT_NEAR(start.x, 400, 1e-6);
  EXPECT_NEAR(start.y, 300, 1e-6);
  EventLogBuilder log;
  log.drag("Right", 400, 300, 480, 250, 4);
  const auto after = playAndDump(dir, log, "after");
  const glm::dvec2 end = project(after, L);
  EXPECT_NEAR(end.x, 480, 1e-6);
  EXPECT_NEAR(end.y, 250, 1e-6);
  EXPECT_NEAR(rotationAngle(qrot(before), qrot(after)), 0.0, 1e-15);
  // Shift + left drag is the same pan for a one-button mouse.
  EventLogBuilder shiftLog;
  shiftLog.drag("Left", 400, 300, 480, 250, 4, /*shift*/ 1);
  const auto shifted = playAndDump(dir, shiftLog, "shift");
  EXPECT_NEAR(glm::length(vec3(shifted["camera"]["position"]) - vec3(after["camera"]["position"])),
              0, 1e-9);
}

TEST(BatchTrackball, ZoomMovesTheEyeAlongTheViewDirectionOnly) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const auto before = playAndDump(dir, EventLogBuilder(), "before");
  EventLogBuilder log;
  log.drag("Middle", 400, 300, 400, 400, 5);
  const auto after = playAndDump(dir, log, "after");
  const glm::dvec3 f0 = vec3(before["camera"]["focal_point"]),
                   f1 = vec3(after["camera"]["focal_point"]);
  EXPECT_NEAR(glm::length(f1 - f0), 0, 1e-12);
  const glm::dvec3 d0 = vec3(before["camera"]["position"]) - f0,
                   d1 = vec3(after["camera"]["position"]) - f1;
  EXPECT_NEAR(glm::length(glm::cross(glm::normalize(d0), glm::normalize(d1))), 0, 1e-12);
  EXPECT_GT(glm::dot(d0, d1), 0);
  // Dragging up by 100 of 600 pixels brings the eye 4^(100/600) closer.
  EXPECT_NEAR(glm::length(d1) / glm::length(d0), std::pow(4.0, -100.0 / 600.0), 1e-9);
  // Ctrl + left drag is the same zoom.
  EventLogBuilder ctrl;
  ctrl.drag("Left", 400, 300, 400, 400, 5, /*control*/ 2);
  const auto c = playAndDump(dir, ctrl, "ctrl");
  EXPECT_NEAR(glm::length(vec3(c["camera"]["position"]) - vec3(after["camera"]["position"])), 0,
              1e-9);
}

TEST(BatchTrackball, WheelZoomNeverReachesOrPassesL) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const auto before = playAndDump(dir, EventLogBuilder(), "before");
  EventLogBuilder one, many;
  one.event("MouseWheelForwardEvent", 400, 300);
  for (int i = 0; i < 400; ++i) {
    many.event("MouseWheelForwardEvent", 400, 300);
  }
  const auto a = playAndDump(dir, one, "one");
  const auto b = playAndDump(dir, many, "many");
  const glm::dvec3 f = vec3(before["camera"]["focal_point"]);
  const glm::dvec3 d0 = vec3(before["camera"]["position"]) - f;
  const glm::dvec3 d1 = vec3(a["camera"]["position"]) - f;
  const glm::dvec3 dn = vec3(b["camera"]["position"]) - f;
  EXPECT_NEAR(glm::length(d1) / glm::length(d0), 0.9, 1e-12);
  EXPECT_GT(glm::length(dn), 0.0);
  EXPECT_GT(glm::dot(glm::normalize(dn), glm::normalize(d0)), 1 - 1e-12); // not flipped
}

TEST(BatchTrackball, SpinKeepsTurningByTheSameAnglePerTickAndStopsOnClick) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  auto spinLog = [](int ticks) {
    EventLogBuilder log;
    log.drag("Left", 400, 300, 440, 310, 4);
    log.ticks(ticks);
    return log;
  };
  const auto s0 = playAndDump(dir, spinLog(0), "s0");
  const auto s5 = playAndDump(dir, spinLog(5), "s5");
  const auto s10 = playAndDump(dir, spinLog(10), "s10");
  // The last move went from (430, 307) to (440, 310): its increment is the spin.
  const double perTick = angleBetween(ballVector(430, 307, W, H), ballVector(440, 310, W, H));
  ASSERT_GT(perTick, 1e-3);
  EXPECT_NEAR(rotationAngle(qrot(s0), qrot(s5)), 5 * perTick, 1e-9);
  EXPECT_NEAR(rotationAngle(qrot(s5), qrot(s10)), 5 * perTick, 1e-9);

  // A click stops it: ticks after the click change nothing.
  EventLogBuilder clicked = spinLog(5);
  clicked.event("LeftButtonPressEvent", 100, 100)
      .event("LeftButtonReleaseEvent", 100, 100)
      .ticks(5);
  const auto c = playAndDump(dir, clicked, "click");
  EXPECT_NEAR(rotationAngle(qrot(s5), qrot(c)), 0.0, 1e-12);

  // So does any key.
  EventLogBuilder keyed = spinLog(5);
  keyed.event("KeyPressEvent", 0, 0, 0, 0, "Shift_L").ticks(5);
  const auto k = playAndDump(dir, keyed, "key");
  EXPECT_NEAR(rotationAngle(qrot(s5), qrot(k)), 0.0, 1e-12);
}

TEST(BatchTrackball, KeysResetPresetsAndProjection) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder log;
  log.drag("Left", 400, 300, 600, 200, 5).key('x', 400, 300);
  const auto s = playAndDump(dir, log, "x");
  const glm::dvec3 d =
      glm::normalize(vec3(s["camera"]["position"]) - vec3(s["camera"]["focal_point"]));
  EXPECT_NEAR(d.x, 1.0, 1e-12);
  EXPECT_NEAR(vec3(s["camera"]["view_up"]).y, 1.0, 1e-12);

  EventLogBuilder iso;
  iso.key('i', 400, 300).key('o', 400, 300);
  const auto si = playAndDump(dir, iso, "iso");
  const glm::dvec3 di =
      glm::normalize(vec3(si["camera"]["position"]) - vec3(si["camera"]["focal_point"]));
  EXPECT_NEAR(di.x, 1 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(di.y, 1 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(si["camera"]["parallel"].get<bool>());

  // 'r' after a pan and zoom frames the scene again: focal point back on the centre.
  const auto initial = playAndDump(dir, EventLogBuilder(), "initial");
  EventLogBuilder reset;
  reset.drag("Right", 400, 300, 500, 350, 3)
      .drag("Middle", 400, 300, 400, 450, 3)
      .key('r', 400, 300);
  const auto sr = playAndDump(dir, reset, "reset");
  EXPECT_NEAR(
      glm::length(vec3(sr["camera"]["focal_point"]) - vec3(initial["camera"]["focal_point"])), 0,
      1e-9);
  EXPECT_NEAR(glm::length(vec3(sr["camera"]["position"]) - vec3(initial["camera"]["position"])), 0,
              1e-9);
}

TEST(BatchTrackball, VtkQuitKeysAreNotInherited) {
  QV_REQUIRE_DISPLAY();
  // A stock style quits on 'e'/'q' and a stock recorder stops there; ours go on.
  TempDir dir;
  EventLogBuilder log;
  log.key('e', 400, 300)
      .key('q', 400, 300)
      .key('3', 400, 300)
      .key('p', 400, 300)
      .drag("Left", 400, 300, 500, 300, 4);
  const std::string recorded = dir.file("recorded.log");
  const auto s = playAndDump(dir, log, "keys", {"--record-events", recorded});
  EXPECT_GT(rotationAngle(glm::dquat(1, 0, 0, 0), qrot(s)), 0.1);
  // The recording holds everything, including what came after 'e' and 'q',
  // and replays to the same state.
  const std::string text = readText(recorded);
  EXPECT_NE(text.find("CharEvent 400 300 0 113 0 q"), std::string::npos) << text;
  EXPECT_NE(text.find("LeftButtonReleaseEvent 500 300"), std::string::npos) << text;
  const std::string replayState = dir.file("replay.json");
  const RunResult r = runQuatview(
      {"--batch", "--size", "800x600", "--play-events", recorded, "--dump-state", replayState});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(readJson(replayState)["camera"], s["camera"]);
}

// Every bound key reaches a command in batch too (batch registers the window's
// add_keyframe and toggle_help itself): no key warns "no command".
TEST(BatchTrackball, EveryBoundKeyRunsACommand) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  EventLogBuilder log;
  for (const auto& b : qv::keyBindings()) {
    for (char c : b.keys) {
      log.key(c, 400, 300);
    }
    log.key('p', 400, 300); // out of object mode again when p picked
  }
  for (const auto& b : qv::keySymBindings()) {
    log.event("KeyPressEvent", 400, 300, b.shift ? 1 : 0, 0, b.keysym);
  }
  writeText(dir.file("keys.log"), log.text());
  const RunResult r =
      runQuatview({"--batch", "--size", "800x600", "--play-events", dir.file("keys.log"),
                   "--save-session", dir.file("keys.json"), "--dump-state", dir.file("s.json")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(r.out.find("no command"), std::string::npos) << r.out;
  EXPECT_EQ(readJson(dir.file("keys.json"))["keyframes"].size(), 2u) << "k and K";
}

TEST(BatchTrackball, DoubleClickOnTheSurfaceMovesTheCentreThere) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const auto before = playAndDump(dir, EventLogBuilder(), "before");
  // Find a pixel on the knot: the initial view is known (trefoil, from +z).
  EventLogBuilder log;
  // (240, 400) lies on the upper-left lobe of the knot in the initial view.
  log.event("LeftButtonPressEvent", 240, 400, 0, 0, "0", 1)
      .event("LeftButtonReleaseEvent", 240, 400);
  log.ticks(20);
  const auto after = playAndDump(dir, log, "dbl");
  const glm::dvec3 L0 = vec3(before["camera"]["center"]), L1 = vec3(after["camera"]["center"]);
  EXPECT_GT(glm::length(L1 - L0), 0.1) << "the double click should have hit the knot";
  // The picked point is now at the view centre, and orientation is unchanged.
  const glm::dvec2 p = project(after, L1);
  EXPECT_NEAR(p.x, 400, 1e-6);
  EXPECT_NEAR(p.y, 300, 1e-6);
  EXPECT_NEAR(rotationAngle(qrot(before), qrot(after)), 0, 1e-12);
}

TEST(BatchCommandLine, BadInputGivesOneLineErrorsAndNonZeroExit) {
  QV_REQUIRE_DISPLAY();
  TempDir dir;
  const std::string bad = dir.file("bad.log");
  writeText(bad, "# StreamVersion 1.1\nMouseMoveEvent 1 2 0 0\nBogusEvent 1 2 0 0 0 0 0\n");
  RunResult r = runQuatview({"--batch", "--play-events", bad});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("bad.log:2:"), std::string::npos) << r.out;

  r = runQuatview({"--batch", dir.file("missing.ply")});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("missing.ply"), std::string::npos) << r.out;

  r = runQuatview({"--batch", "--size", "0x10"});
  EXPECT_NE(r.exitCode, 0);
  EXPECT_NE(r.out.find("--size"), std::string::npos) << r.out;

  r = runQuatview({"--batch", "--no-such-option"});
  EXPECT_NE(r.exitCode, 0);
}

TEST(BatchCommandLine, HelpAndVersionNeedNoDisplay) {
  const RunResult help = runQuatview({"--help"});
  EXPECT_EQ(help.exitCode, 0);
  EXPECT_NE(help.out.find("--play-events"), std::string::npos);
  const RunResult version = runQuatview({"--version"});
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_NE(version.out.find("quatview 0."), std::string::npos);
}
