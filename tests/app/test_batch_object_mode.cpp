// SPDX-License-Identifier: BSD-3-Clause
// End to end: object mode (P) from recorded logs, reference (9.5)/(9.6).
#include "BatchHarness.h"
#include "CameraCheck.h"

using namespace qvtest;

namespace {
constexpr int W = 800, H = 600;

// An axis-aligned box as OFF text: [x0, x0 + size]^3 shifted by (x0, y0, z0).
std::string boxOff(double x0, double y0, double z0, double size) {
  std::string s = "OFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i) {
    s += std::to_string(x0 + size * (i & 1)) + " " + std::to_string(y0 + size * ((i >> 1) & 1)) +
         " " + std::to_string(z0 + size * ((i >> 2) & 1)) + "\n";
  }
  s += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  return s;
}

glm::dmat4 matrixOf(const nlohmann::json& object) {
  glm::dmat4 m(1.0);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m[c][r] = object["matrix"][4 * r + c].get<double>();
    }
  }
  return m;
}

struct Scene2 {
  TempDir dir;
  std::string left, right;
  Scene2() {
    left = dir.file("left.off");
    right = dir.file("right.off");
    writeText(left, boxOff(-2.0, -0.5, -0.5, 1.0));
    writeText(right, boxOff(1.0, -0.5, -0.5, 1.0));
  }
  nlohmann::json run(const EventLogBuilder& log, const std::string& tag, bool both = true) {
    const std::string logPath = dir.file(tag + ".log"), state = dir.file(tag + ".json");
    writeText(logPath, log.text());
    std::vector<std::string> args = {"--batch", "--size",       "800x600", "--play-events",
                                     logPath,   "--dump-state", state};
    args.push_back(left);
    if (both) {
      args.push_back(right);
    }
    const RunResult r = runQuatview(args);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    return readJson(state);
  }
};

// Display position of a world point in the initial view of a scene.
glm::dvec2 at(const nlohmann::json& state, const glm::dvec3& p) {
  return project(state, p);
}
} // namespace

TEST(BatchObjectMode, PickSelectsTheObjectUnderTheCursorAndMovesNothing) {
  QV_REQUIRE_DISPLAY();
  Scene2 s;
  const auto initial = s.run(EventLogBuilder(), "initial");
  const glm::dvec2 pr = at(initial, {1.5, 0, 0.5}), pl = at(initial, {-1.5, 0, 0.5});
  EventLogBuilder pickRight, pickLeft;
  pickRight.key('p', int(pr.x), int(pr.y));
  pickLeft.key('p', int(pl.x), int(pl.y));
  const auto r = s.run(pickRight, "right");
  EXPECT_EQ(r["mode"], "object");
  EXPECT_EQ(r["selected"], "right");
  const auto l = s.run(pickLeft, "left");
  EXPECT_EQ(l["selected"], "left");
  EXPECT_EQ(l["camera"], initial["camera"]); // picking moves nothing
  EXPECT_EQ(l["objects"], initial["objects"]);
  // P over empty space stays in camera mode.
  EventLogBuilder empty;
  empty.key('p', 400, 580);
  EXPECT_EQ(s.run(empty, "empty")["mode"], "camera");
}

TEST(BatchObjectMode, DragRotatesTheObjectAboutItsCentreByTheBallAngleAndFreezesTheCamera) {
  QV_REQUIRE_DISPLAY();
  Scene2 s;
  const auto initial = s.run(EventLogBuilder(), "initial", false);
  // One box alone is framed at the view centre; grab it there.
  EventLogBuilder log;
  log.key('p', 400, 300).drag("Left", 400, 300, 520, 300, 6);
  const auto st = s.run(log, "rot", false);
  EXPECT_EQ(st["camera"], initial["camera"]);
  const glm::dmat4 m = matrixOf(st["objects"][0]);
  const glm::dvec3 c(-1.5, 0, 0); // the left box's centre
  EXPECT_NEAR(glm::length(glm::dvec3(m * glm::dvec4(c, 1)) - c), 0, 1e-9);
  const double expected = angleBetween(ballVector(400, 300, W, H), ballVector(520, 300, W, H));
  const glm::dquat q = glm::quat_cast(glm::dmat3(m));
  EXPECT_NEAR(rotationAngle(glm::dquat(1, 0, 0, 0), q), expected, 1e-9);
  // Dragging right turns the front of the object to the right: about +y.
  EXPECT_NEAR(glm::normalize(glm::dvec3(q.x, q.y, q.z)).y * (q.w < 0 ? -1 : 1), 1.0, 1e-9);

  // After release (P again), a drag moves the camera and not the object.
  EventLogBuilder after = log;
  after.key('p', 400, 300).drag("Left", 400, 300, 450, 330, 3);
  const auto st2 = s.run(after, "after", false);
  EXPECT_EQ(st2["mode"], "camera");
  EXPECT_EQ(st2["objects"][0]["matrix"], st["objects"][0]["matrix"]);
  EXPECT_NE(st2["camera"], initial["camera"]);
}

TEST(BatchObjectMode, EscapeReleasesAndASecondPickContinuesWithoutAJump) {
  QV_REQUIRE_DISPLAY();
  Scene2 s;
  EventLogBuilder first;
  first.key('p', 400, 300).drag("Left", 400, 300, 480, 330, 4);
  first.event("KeyPressEvent", 400, 300, 0, 27, "Escape");
  const auto a = s.run(first, "first", false);
  EXPECT_EQ(a["mode"], "camera");
  EventLogBuilder second = first;
  second.key('p', 400, 300);
  const auto b = s.run(second, "second", false);
  EXPECT_EQ(b["mode"], "object");
  EXPECT_EQ(b["objects"][0]["matrix"], a["objects"][0]["matrix"]); // nothing jumps
  second.drag("Left", 400, 300, 320, 260, 4); // steps of exactly (-20, -10): one plane
  const auto c = s.run(second, "third", false);
  const glm::dmat4 m1 = matrixOf(a["objects"][0]), m2 = matrixOf(c["objects"][0]);
  const glm::dvec3 centre(-1.5, 0, 0);
  EXPECT_NEAR(glm::length(glm::dvec3(m2 * glm::dvec4(centre, 1)) - centre), 0, 1e-9);
  // The second drag's rotation is composed after the first.
  const glm::dmat3 r2 = glm::dmat3(m2) * glm::transpose(glm::dmat3(m1));
  const double expected = angleBetween(ballVector(400, 300, W, H), ballVector(320, 260, W, H));
  EXPECT_NEAR(rotationAngle(glm::dquat(1, 0, 0, 0), glm::quat_cast(r2)), expected, 1e-9);
}

TEST(BatchObjectMode, PanMovesTheGrabbedPointWithTheCursor) {
  QV_REQUIRE_DISPLAY();
  Scene2 s;
  const auto initial = s.run(EventLogBuilder(), "initial", false);
  // The front face's centre (z = 0.5) is under the view centre.
  const glm::dvec3 grabbed(-1.5, 0, 0.5);
  const glm::dvec2 start = at(initial, grabbed);
  EventLogBuilder log;
  log.key('p', int(start.x), int(start.y))
      .drag("Right", int(start.x), int(start.y), int(start.x) + 90, int(start.y) - 40, 5);
  const auto st = s.run(log, "pan", false);
  EXPECT_EQ(st["camera"], initial["camera"]);
  const glm::dvec3 moved = glm::dvec3(matrixOf(st["objects"][0]) * glm::dvec4(grabbed, 1));
  const glm::dvec2 end = at(st, moved);
  EXPECT_NEAR(end.x, int(start.x) + 90, 0.5);
  EXPECT_NEAR(end.y, int(start.y) - 40, 0.5);
  // Parallel to the view plane: depth unchanged.
  EXPECT_NEAR(moved.z, grabbed.z, 1e-9);
}

TEST(BatchObjectMode, ZoomMovesTheObjectAlongTheLineFromTheCamera) {
  QV_REQUIRE_DISPLAY();
  Scene2 s;
  const auto initial = s.run(EventLogBuilder(), "initial");
  const glm::dvec2 pr = at(initial, {1.5, 0, 0.5});
  EventLogBuilder log;
  log.key('p', int(pr.x), int(pr.y)).event("MouseWheelForwardEvent", int(pr.x), int(pr.y));
  log.drag("Middle", int(pr.x), int(pr.y), int(pr.x), int(pr.y) + 60, 3);
  const auto st = s.run(log, "zoom");
  const glm::dvec3 eye = vec3(initial["camera"]["position"]);
  const glm::dvec3 c0(1.5, 0, 0);
  const glm::dvec3 c1 = glm::dvec3(matrixOf(st["objects"][1]) * glm::dvec4(c0, 1));
  EXPECT_NEAR(glm::length(glm::cross(glm::normalize(c1 - eye), glm::normalize(c0 - eye))), 0, 1e-9);
  const double ratio = glm::length(c1 - eye) / glm::length(c0 - eye);
  EXPECT_NEAR(ratio, 0.9 * std::pow(4.0, -60.0 / 600.0), 1e-9);
  EXPECT_EQ(st["objects"][0]["matrix"], initial["objects"][0]["matrix"]); // the other one stays
}

TEST(BatchObjectMode, ObjectsSpinAfterARelease) {
  QV_REQUIRE_DISPLAY();
  Scene2 s;
  auto spin = [](int ticks) {
    EventLogBuilder log;
    log.key('p', 400, 300).drag("Left", 400, 300, 440, 300, 4).ticks(ticks);
    return log;
  };
  const auto a = s.run(spin(0), "a", false), b = s.run(spin(4), "b", false);
  const glm::dmat3 ra = glm::dmat3(matrixOf(a["objects"][0])),
                   rb = glm::dmat3(matrixOf(b["objects"][0]));
  const double perTick = angleBetween(ballVector(430, 300, W, H), ballVector(440, 300, W, H));
  EXPECT_NEAR(rotationAngle(glm::quat_cast(ra), glm::quat_cast(rb)), 4 * perTick, 1e-9);
}
