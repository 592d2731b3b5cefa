// SPDX-License-Identifier: BSD-3-Clause
// End to end (issue 18): the section plane (--clip, c, Shift+C, a picked
// plane dragged as an object by (9.5)/(9.6), a keyframed sweep) and
// measurements (m), through recorded logs and batch runs.
#include "BatchHarness.h"
#include "CameraCheck.h"
#include "PngImage.h"
#include "TetraBlock.h"
#include "fields/Colormap.h"

#include <cmath>
#include <filesystem>
#include <iostream>

using namespace qvtest;

namespace {
constexpr int W = 800, H = 600;
constexpr double kPi = 3.14159265358979323846;

// A UV sphere of radius r about the origin as OFF text, faces outwards.
std::string sphereOff(double r, int slices = 48, int stacks = 24) {
  std::string pts, faces;
  int nv = 0, nf = 0;
  pts += "0 0 " + std::to_string(r) + "\n"; // north pole: vertex 0
  ++nv;
  for (int j = 1; j < stacks; ++j) {
    const double t = kPi * j / stacks;
    for (int i = 0; i < slices; ++i) {
      const double p = 2 * kPi * i / slices;
      pts += std::to_string(r * std::sin(t) * std::cos(p)) + " " +
             std::to_string(r * std::sin(t) * std::sin(p)) + " " + std::to_string(r * std::cos(t)) +
             "\n";
      ++nv;
    }
  }
  pts += "0 0 " + std::to_string(-r) + "\n";
  const int south = nv++;
  auto ring = [&](int j, int i) {
    return 1 + (j - 1) * slices + (i % slices);
  };
  for (int i = 0; i < slices; ++i) {
    faces += "3 0 " + std::to_string(ring(1, i)) + " " + std::to_string(ring(1, i + 1)) + "\n";
    faces += "3 " + std::to_string(south) + " " + std::to_string(ring(stacks - 1, i + 1)) + " " +
             std::to_string(ring(stacks - 1, i)) + "\n";
    nf += 2;
    for (int j = 1; j + 1 < stacks; ++j) {
      faces += "4 " + std::to_string(ring(j, i)) + " " + std::to_string(ring(j + 1, i)) + " " +
               std::to_string(ring(j + 1, i + 1)) + " " + std::to_string(ring(j, i + 1)) + "\n";
      ++nf;
    }
  }
  return "OFF\n" + std::to_string(nv) + " " + std::to_string(nf) + " 0\n" + pts + faces;
}

// The box [-1, 1]^3, faces outwards.
std::string boxOff() {
  std::string s = "OFF\n8 6 0\n";
  for (int i = 0; i < 8; ++i) {
    s += std::to_string(i & 1 ? 1 : -1) + " " + std::to_string(i & 2 ? 1 : -1) + " " +
         std::to_string(i & 4 ? 1 : -1) + "\n";
  }
  return s + "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
}

glm::dvec3 worldOf(const nlohmann::json& j) {
  return vec3(j);
}

struct Files {
  TempDir dir;
  std::string sphere = dir.file("sphere.off");
  std::string box = dir.file("box.off");
  Files() {
    writeText(sphere, sphereOff(1.0));
    writeText(box, boxOff());
  }
};
} // namespace

namespace {

// A session key frame (file format version 1) at time `t`, looking down -z
// from z_eye at the origin, with the section plane through `origin`.
nlohmann::json clipKey(double t, double zEye, const nlohmann::json& origin,
                       const nlohmann::json& normal) {
  return nlohmann::json{{"time", t},
                        {"interpolation", "linear"},
                        {"camera",
                         {{"q_rot", {0, 0, 0, 1}},
                          {"center", {0, 0, 0}},
                          {"z_eye", zEye},
                          {"t", {0, 0, 0}},
                          {"view_angle", 30},
                          {"parallel", false}}},
                        {"clip", {{"enabled", true}, {"origin", origin}, {"normal", normal}}}};
}

} // namespace

TEST(BatchInspect, ClipKeepsOnlyTheSideTheNormalPointsInto) {
  QV_REQUIRE_DISPLAY();
  Files f;
  const std::string shot = f.dir.file("clip.png"), state = f.dir.file("clip.json");
  const auto r = runQuatview({"--batch", "--size", "800x600", f.sphere, "--clip", "0,0,0,1,0,0",
                              "--screenshot", shot, "--dump-state", state});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const auto st = readJson(state);
  EXPECT_EQ(st["clip"]["enabled"], true);
  EXPECT_EQ(st["clip"]["normal"], nlohmann::json::array({1.0, 0.0, 0.0}));
  const double centre = project(st, {0, 0, 0}).x;
  ASSERT_NEAR(centre, W / 2.0, 1.0); // seen from +z, the sphere's centre in the middle
  const Png img = readPng(shot);
  int left = 0, right = 0;
  for (int y = 0; y < img.h; ++y) {
    for (int x = 1; x < img.w; ++x) {
      if (isMesh(img, x, y)) {
        (x < centre - 3 ? left : right)++;
      }
    }
  }
  EXPECT_EQ(left, 0) << "mesh pixels left of the centre; the image is " << shot;
  EXPECT_GT(right, 20000) << shot; // the right half of the sphere is there
  // Everything removed: a warning, not a failure.
  const auto gone = runQuatview(
      {"--batch", f.sphere, "--clip", "5,0,0,1,0,0", "--dump-state", f.dir.file("gone.json")});
  EXPECT_EQ(gone.exitCode, 0) << gone.out;
  EXPECT_NE(gone.out.find("removes every face"), std::string::npos) << gone.out;
  EXPECT_EQ(readJson(f.dir.file("gone.json"))["clip"]["keeps_any_face"], false);
}

TEST(BatchInspect, BadClipPlanesAreRefusedWithAMessage) {
  Files f;
  for (const std::string bad : {"0,0,0,0,0,0", "0,0,0,nan,0,1", "1,2,3", "0,0,0,inf,0,0"}) {
    const auto r = runQuatview({"--batch", f.sphere, "--clip", bad});
    EXPECT_NE(r.exitCode, 0) << bad;
    EXPECT_NE(r.out.find("--clip"), std::string::npos) << r.out;
  }
}

TEST(BatchInspect, CTogglesAPlaneThroughTheCentreFacingTheCameraAndShiftCFlipsIt) {
  QV_REQUIRE_DISPLAY();
  Files f;
  EventLogBuilder on;
  on.key('c', 400, 300);
  const auto a = playAndDump(f.dir, on, "on", {f.sphere});
  EXPECT_EQ(a["clip"]["enabled"], true);
  const glm::dvec3 eye = vec3(a["camera"]["position"]), focal = vec3(a["camera"]["focal_point"]);
  const glm::dvec3 n = worldOf(a["clip"]["normal"]);
  EXPECT_NEAR(glm::dot(n, glm::normalize(focal - eye)), 1.0, 1e-12); // away from the eye
  EXPECT_NEAR(glm::length(worldOf(a["clip"]["origin"]) - vec3(a["camera"]["center"])), 0, 1e-12);
  EventLogBuilder flip = on;
  flip.key('C', 400, 300);
  const auto b = playAndDump(f.dir, flip, "flip", {f.sphere});
  EXPECT_NEAR(glm::length(worldOf(b["clip"]["normal"]) + n), 0, 1e-15);
  EventLogBuilder off = flip;
  off.key('c', 400, 300);
  EXPECT_EQ(playAndDump(f.dir, off, "off", {f.sphere})["clip"]["enabled"], false);
}

TEST(BatchInspect, APickedPlaneTurnsByTheProjectedBallAngleAboutItsOrigin) {
  QV_REQUIRE_DISPLAY();
  Files f;
  // c shows the plane facing the camera: its normal stroke ends under the
  // view centre, so P there picks the plane, not the sphere behind it.
  EventLogBuilder log;
  log.key('c', 400, 300).key('p', 400, 300);
  const auto picked = playAndDump(f.dir, log, "picked", {f.sphere});
  ASSERT_EQ(picked["mode"], "object");
  EXPECT_EQ(picked["clip"]["picked"], true);
  EXPECT_TRUE(picked["selected"].is_null()); // no object is picked
  log.drag("Left", 400, 300, 520, 300, 6);
  const auto turned = playAndDump(f.dir, log, "turned", {f.sphere});
  EXPECT_EQ(turned["camera"], picked["camera"]); // the camera is frozen
  const glm::dvec3 n0 = worldOf(picked["clip"]["normal"]), n1 = worldOf(turned["clip"]["normal"]);
  const double expected = angleBetween(ballVector(400, 300, W, H), ballVector(520, 300, W, H));
  EXPECT_NEAR(angleBetween(n0, n1), expected, 1e-9); // the drag's axis (+y) is across the normal
  EXPECT_NEAR(n1.y, 0.0, 1e-12);
  EXPECT_EQ(turned["clip"]["origin"], picked["clip"]["origin"]); // turned about its origin
  // The sphere itself did not move.
  EXPECT_EQ(turned["objects"][0]["matrix"], picked["objects"][0]["matrix"]);
}

TEST(BatchInspect, AKeyframedSweepRendersTheCutMoving) {
  QV_REQUIRE_DISPLAY();
  Files f;
  // From +z, a plane with normal +x sweeps from x = -0.6 to x = 0.6.
  const std::string session = f.dir.file("sweep.json");
  auto key = [](double t, double x) {
    return clipKey(t, 4.5, {x, 0, 0}, {1, 0, 0});
  };
  nlohmann::json s = {{"format", "quatview-session"},
                      {"version", 1},
                      {"cycle", "once"},
                      {"closed", false},
                      {"keyframe_spacing", 1.0},
                      {"meshes", {{{"name", "sphere"}, {"path", "sphere.off"}}}},
                      {"keyframes", {key(0.0, -0.6), key(1.0, 0.6)}}};
  writeText(session, s.dump(1));
  const std::string frames = f.dir.file("frames");
  const auto r = runQuatview({"--batch", "--session", session, "--size", "800x600", "--fps", "2",
                              "--export-frames", frames});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  std::vector<int> firstColumn;
  for (int i = 0; i < 3; ++i) {
    const std::string path = frames + "/frame_0000" + std::to_string(i) + ".png";
    const Png img = readPng(path);
    int first = img.w;
    for (int y = 0; y < img.h; ++y) {
      for (int x = 1; x < img.w; ++x) {
        if (isMesh(img, x, y)) {
          first = std::min(first, x);
          break;
        }
      }
    }
    firstColumn.push_back(first);
  }
  // The cut's edge moves right, by the projection of 0.6 each half second.
  EXPECT_LT(firstColumn[0] + 40, firstColumn[1]) << frames;
  EXPECT_LT(firstColumn[1] + 40, firstColumn[2]) << frames;
  EXPECT_NEAR(firstColumn[1], W / 2, 3) << frames; // x = 0 at t = 0.5

  // A mesh the session keeps whole ("clipped": false) is not cut at all.
  s["meshes"][0]["clipped"] = false;
  writeText(session, s.dump(1));
  const std::string whole = f.dir.file("whole.png");
  const auto w = runQuatview({"--batch", "--session", session, "--size", "800x600", "--time", "0.5",
                              "--screenshot", whole});
  ASSERT_EQ(w.exitCode, 0) << w.out;
  const Png img = readPng(whole);
  int left = 0;
  for (int y = 0; y < img.h; ++y) {
    for (int x = 1; x < W / 2 - 5; ++x) {
      left += isMesh(img, x, y) ? 1 : 0;
    }
  }
  EXPECT_GT(left, 20000) << whole; // the left half is there
}

TEST(BatchInspect, MeasuringTwoPointsOfABoxFaceGivesTheirDistance) {
  QV_REQUIRE_DISPLAY();
  Files f;
  const auto initial = playAndDump(f.dir, EventLogBuilder(), "initial", {f.box});
  // The front face z = 1; two points on it one unit apart.
  const glm::dvec2 a = project(initial, {-0.5, 0.2, 1}), b = project(initial, {0.5, 0.2, 1});
  EventLogBuilder log;
  log.key('m', int(std::lround(a.x)), int(std::lround(a.y)));
  log.key('m', int(std::lround(b.x)), int(std::lround(b.y)));
  const std::string saved = f.dir.file("measured.json");
  const auto st = playAndDump(f.dir, log, "measure", {f.box, "--save-session", saved});
  ASSERT_EQ(st["measurements"].size(), 1u);
  const auto& m = st["measurements"][0];
  EXPECT_NEAR(m["distance"].get<double>(), 1.0, 0.01);
  std::cout << "[inspect] two points 1 apart on a box face measure " << m["distance"].get<double>()
            << std::endl;
  EXPECT_NEAR(worldOf(m["a"]).z, 1.0, 1e-6); // on the surface, not the background
  EXPECT_NEAR(worldOf(m["b"]).z, 1.0, 1e-6);
  EXPECT_EQ(m["name"], "m1");
  // m over empty space says so and measures nothing.
  EventLogBuilder empty;
  empty.key('m', 5, 5);
  const std::string logPath = f.dir.file("empty.log");
  writeText(logPath, empty.text());
  const auto r = runQuatview(
      {"--batch", f.box, "--play-events", logPath, "--dump-state", f.dir.file("empty.json")});
  EXPECT_NE(r.out.find("no surface under the cursor"), std::string::npos) << r.out;
  EXPECT_TRUE(readJson(f.dir.file("empty.json"))["measurements"].empty());
  // The session keeps it, and a session read and written again is the same text.
  ASSERT_EQ(readJson(saved)["measurements"].size(), 1u);
  const std::string again = f.dir.file("again.json");
  const auto r2 = runQuatview({"--batch", "--session", saved, "--save-session", again,
                               "--dump-state", f.dir.file("again-state.json")});
  ASSERT_EQ(r2.exitCode, 0) << r2.out;
  EXPECT_EQ(readText(again), readText(saved));
  EXPECT_EQ(readJson(f.dir.file("again-state.json"))["measurements"], st["measurements"]);
}

TEST(BatchInspect, MeasurementsFollowTheirObjectInObjectMode) {
  QV_REQUIRE_DISPLAY();
  Files f;
  const auto initial = playAndDump(f.dir, EventLogBuilder(), "initial", {f.box});
  const glm::dvec2 a = project(initial, {-0.5, 0.2, 1}), b = project(initial, {0.5, -0.3, 1});
  EventLogBuilder log;
  log.key('m', int(std::lround(a.x)), int(std::lround(a.y)));
  log.key('m', int(std::lround(b.x)), int(std::lround(b.y)));
  const auto before = playAndDump(f.dir, log, "before", {f.box});
  log.key('p', 400, 300).drag("Left", 400, 300, 480, 340, 4).drag("Right", 400, 300, 350, 280, 3);
  const auto after = playAndDump(f.dir, log, "after", {f.box});
  glm::dmat4 m(1.0);
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m[c][r] = after["objects"][0]["matrix"][4 * r + c].get<double>();
    }
  }
  ASSERT_GT(glm::length(glm::dvec3(m[3])), 1e-3); // the box moved
  const auto& m0 = before["measurements"][0];
  const auto& m1 = after["measurements"][0];
  for (const char* end : {"a", "b"}) {
    const glm::dvec3 moved = glm::dvec3(m * glm::dvec4(worldOf(m0[end]), 1.0));
    EXPECT_NEAR(glm::length(worldOf(m1[end]) - moved), 0.0, 1e-9) << end;
  }
  EXPECT_NEAR(m1["distance"].get<double>(), m0["distance"].get<double>(), 1e-9); // rigid
}

TEST(BatchInspect, AKeyedPlaneRoundTripsThroughASessionByteForByte) {
  QV_REQUIRE_DISPLAY();
  Files f;
  EventLogBuilder log;
  log.key('c', 400, 300).key('k', 400, 300).key('p', 400, 300);
  log.drag("Left", 400, 300, 470, 260, 4).key('p', 400, 300).key('k', 400, 300);
  const std::string first = f.dir.file("first.json"), second = f.dir.file("second.json");
  const auto st = playAndDump(f.dir, log, "keyed", {f.sphere, "--save-session", first});
  const auto saved = readJson(first);
  ASSERT_EQ(saved["keyframes"].size(), 2u);
  EXPECT_EQ(saved["keyframes"][1]["clip"]["normal"], st["clip"]["normal"]);
  EXPECT_NE(saved["keyframes"][0]["clip"]["normal"], saved["keyframes"][1]["clip"]["normal"]);
  const auto r = runQuatview({"--batch", "--session", first, "--save-session", second});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_EQ(readText(second), readText(first));
}

// Issue 30: a key-framed sweep through a volume renders a solid cut at each
// frame: from +z, a plane with normal -z (the part above it goes) moves from
// z = -0.6 to z = 0.6, and the middle of each exported frame shows the
// colour of the field's value on the plane there (10 x + 5 z at x = 0).
TEST(BatchInspect, AKeyframedSweepThroughAVolumeShowsTheFieldOnThePlane) {
  QV_REQUIRE_DISPLAY();
  Files f;
  writeTetraBlock(f.dir.file("block.vtu"),
                  [](double x, double, double z) { return 10 * x + 5 * z; });
  auto key = [](double t, double z) {
    return clipKey(t, 6.0, {0, 0, z}, {0, 0, -1});
  };
  const nlohmann::json s = {{"format", "quatview-session"},
                            {"version", 1},
                            {"cycle", "once"},
                            {"closed", false},
                            {"keyframe_spacing", 1.0},
                            {"meshes",
                             {{{"name", "block"},
                               {"path", "block.vtu"},
                               {"coloring", {{"array", "temperature"}, {"range", {-15, 15}}}}}}},
                            {"keyframes", {key(0.0, -0.6), key(1.0, 0.6)}}};
  const std::string session = f.dir.file("sweep.json");
  writeText(session, s.dump(1));
  const std::string frames = f.dir.file("frames");
  const auto r = runQuatview({"--batch", "--session", session, "--size", "800x600", "--fps", "2",
                              "--export-frames", frames});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const qv::ColormapTable& viridis = *qv::findColormap("viridis");
  for (int i = 0; i < 3; ++i) {
    const double z = -0.6 + 0.6 * i;
    const qv::Rgb want = qv::colormapColor(viridis, (5 * z + 15) / 30);
    const std::string path = frames + "/frame_0000" + std::to_string(i) + ".png";
    const Png img = readPng(path);
    ASSERT_EQ(img.w, W) << path;
    const unsigned char* mid = img.at(W / 2, H / 2);
    EXPECT_NEAR(mid[0], 255 * want.r, 10) << path;
    EXPECT_NEAR(mid[1], 255 * want.g, 10) << path;
    EXPECT_NEAR(mid[2], 255 * want.b, 10) << path;
  }
}

// Issue 30: --threshold on a two-material block (cell array "mat": 1 for
// x < 0, 2 for x >= 0) shows only material 2, as its own solid: from the
// front (+z), the right half of the block's picture, coloured by the
// material; a bad range or array is refused naming the option's problem.
TEST(BatchInspect, AThresholdShowsOneMaterialAsItsOwnSolid) {
  QV_REQUIRE_DISPLAY();
  Files f;
  const std::string block = f.dir.file("block.vtu");
  writeTetraBlock(block, [](double x, double, double) { return x; });
  auto shot = [&](const std::string& name, std::vector<std::string> extra) {
    const std::string png = f.dir.file(name + ".png");
    std::vector<std::string> args = {"--batch", "--size", "300x300", block, "--screenshot", png};
    args.insert(args.end(), extra.begin(), extra.end());
    const RunResult r = runQuatview(args);
    EXPECT_EQ(r.exitCode, 0) << r.out;
    return readPng(png);
  };
  const Png whole = shot("whole", {"--color-by", "mat"});
  const Png two = shot("two", {"--color-by", "mat", "--threshold", "mat,2,2"});
  // The object's extent across the middle row and down the middle column
  // (the background is a vertical gradient: compared within the row, and
  // down the column against the left edge's pixel of the same row).
  auto extent = [](const Png& p, bool across) {
    int first = -1, last = -1;
    for (int i = 0; i < (across ? p.w : p.h); ++i) {
      const int x = across ? i : p.w / 2, y = across ? p.h / 2 : i;
      const unsigned char* bg = p.at(0, y);
      const unsigned char* c = p.at(x, y);
      if (std::abs(c[0] - bg[0]) + std::abs(c[1] - bg[1]) + std::abs(c[2] - bg[2]) > 30) {
        first = first < 0 ? i : first;
        last = i;
      }
    }
    return std::pair<int, int>{first, last};
  };
  const auto allX = extent(whole, true), allY = extent(whole, false);
  const auto keptX = extent(two, true), keptY = extent(two, false);
  ASSERT_GE(allX.first, 0);
  ASSERT_GE(keptX.first, 0) << "nothing drawn of material 2";
  // The block is 2 x 2 x 2 and material 2 its half x >= 0: from the front,
  // a square, then (framed again: what is drawn) a rectangle half as wide.
  const double wholeAspect = double(allX.second - allX.first) / double(allY.second - allY.first);
  const double keptAspect = double(keptX.second - keptX.first) / double(keptY.second - keptY.first);
  EXPECT_NEAR(wholeAspect, 1.0, 0.1);
  EXPECT_NEAR(keptAspect, 0.5, 0.1) << "material 2 is half the block";
  const auto kept = keptX;
  // The kept half is material 2's colour (the top of the map), the whole
  // block's left half material 1's.
  const qv::Rgb top = qv::colormapColor(*qv::findColormap("viridis"), 1.0);
  const unsigned char* c = two.at((kept.first + kept.second) / 2, 150);
  EXPECT_NEAR(c[0], 255 * top.r, 30);
  EXPECT_NEAR(c[1], 255 * top.g, 30);
  EXPECT_NEAR(c[2], 255 * top.b, 30);

  for (const auto& [arg, word] : std::vector<std::pair<std::string, std::string>>{
           {"mat,5,9", "no value of 'mat' lies in"},
           {"nothing,1,2", "nothing"},
           {"mat,3,1", "minimum is above its maximum"},
           {"mat,two", "--threshold wants NAME,MIN,MAX"}}) {
    const RunResult r = runQuatview({"--batch", block, "--threshold", arg});
    EXPECT_NE(r.exitCode, 0) << arg;
    EXPECT_NE(r.out.find(word), std::string::npos) << arg << ": " << r.out;
  }
}
