// SPDX-License-Identifier: BSD-3-Clause
// The ParaView hand-off (docs/scaling.md): the generated pvbatch script run
// serially, under 'mpiexec pvbatch' (one parallel server) and under
// 'mpiexec pvbatch --no-mpi' (frames split across processes). ParaView's
// cameras must be quatview's at every frame, the frames the right size, and
// the silhouettes those of the same frames rendered here with plain VTK the
// way quatview draws them (camera from cameraFrame, object matrix as the
// actor's user matrix). And the .pvcc camera file must load into ParaView.
//
// Needs pvbatch and ParaView's Python modules (scripts/setup-paraview.sh);
// without them the pvbatch tests skip, or fail when QUATVIEW_REQUIRE_PARAVIEW
// is set. They render, so they need an X display like the other image tests.
//
// This file: pvbatch renders, serially and under MPI, against quatview.
#include "ParaViewHarness.h"
#include "RampMesh.h"
#include "TetraBlock.h"
#include "fields/Colormap.h"

#include <gtest/gtest.h>

using namespace qvpv;

TEST(ParaViewExport, PvbatchMatchesQuatview) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  const Scene scene = makeScene(dir);
  qv::exportParaViewScript(scene.session, scene.sessionPath, scene.exportDir, options());
  const std::string script = (fs::path(scene.exportDir) / qv::kParaViewScriptName).string();
  const std::string cameras = dir.file("cameras.json");
  // Default output folder: frames/ beside the script; quatview's gradient.
  const auto r = runPvbatch("", {}, script, {"--cameras-json", cameras});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);

  const auto expected = expectedFrames(scene);
  ASSERT_EQ(expected.size(), 17u);
  const double camErr = checkCameras({readJsonFile(cameras)}, expected, 1);
  const auto reference = quatviewMasks(scene, expected);
  double mean = 0.0;
  const double minAgree =
      checkFrames((fs::path(scene.exportDir) / "frames").string(), reference, false, mean);
  report("pvbatch", camErr, minAgree, mean);

  // The background is quatview's gradient: bottom and top rows of frame 0.
  const Image first = readPng((fs::path(scene.exportDir) / "frames" / "frame_00000.png").string());
  ASSERT_EQ(first.width, kWidth);
  const qv::ParaViewExportOptions o = options();
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(first.at(0, 0)[c], 255.0 * o.backgroundBottom[c], 4.0) << "channel " << c;
    EXPECT_NEAR(first.at(0, kHeight - 1)[c], 255.0 * o.backgroundTop[c], 4.0) << "channel " << c;
  }
}

TEST(ParaViewExport, MpiexecPvbatchRendersEveryFrameInParallel) {
  QV_REQUIRE_PARAVIEW(true);
  TempDir dir;
  const Scene scene = makeScene(dir);
  qv::exportParaViewScript(scene.session, scene.sessionPath, scene.exportDir, options());
  const std::string script = (fs::path(scene.exportDir) / qv::kParaViewScriptName).string();
  const std::string cameras = dir.file("cameras.json");
  const std::string out = dir.file("mpi-frames");
  // One parallel server of two ranks: rank 0 runs the script, each mesh is
  // spread over both ranks, every frame is composited from both.
  const auto r =
      runPvbatch(kMpiexec, {}, script,
                 {"--out", out, "--cameras-json", cameras, "--mask-background", "--redistribute"});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);

  const auto expected = expectedFrames(scene);
  const double camErr = checkCameras({readJsonFile(cameras)}, expected, 2);
  double mean = 0.0;
  const double minAgree = checkFrames(out, quatviewMasks(scene, expected), true, mean);
  report("mpiexec -n 2 pvbatch --redistribute", camErr, minAgree, mean);
}

TEST(ParaViewExport, MpiexecNoMpiSplitsFramesAcrossProcesses) {
  QV_REQUIRE_PARAVIEW(true);
  TempDir dir;
  const Scene scene = makeScene(dir);
  qv::exportParaViewScript(scene.session, scene.sessionPath, scene.exportDir, options());
  const std::string script = (fs::path(scene.exportDir) / qv::kParaViewScriptName).string();
  const std::string out = dir.file("split-frames");
  // Two independent pvbatch processes; each renders the frames i % 2 == rank.
  const auto r =
      runPvbatch(kMpiexec, {"--no-mpi"}, script,
                 {"--out", out, "--cameras-json", dir.file("cameras.json"), "--mask-background"});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);

  const json part0 = readJsonFile(dir.file("cameras.part0.json"));
  const json part1 = readJsonFile(dir.file("cameras.part1.json"));
  EXPECT_EQ(part0.value("part", json()), json::array({0, 2}));
  EXPECT_EQ(part1.value("part", json()), json::array({1, 2}));
  for (const json& f : part0.at("frames")) {
    EXPECT_EQ(f.at("frame").get<int>() % 2, 0);
  }
  const auto expected = expectedFrames(scene);
  const double camErr = checkCameras({part0, part1}, expected, 1);
  double mean = 0.0;
  const double minAgree = checkFrames(out, quatviewMasks(scene, expected), true, mean);
  report("mpiexec -n 2 pvbatch --no-mpi", camErr, minAgree, mean);
}

// The command a user runs: `quatview --export-paraview DIR SESSION.json`
// needs no display and writes the script and the first frame's camera.
TEST(ParaViewExport, PvbatchFramesMatchQuatviewsExportedFrames) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  const Scene scene = makeScene(dir);
  const std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
  const std::string out = dir.file("cli");
  const auto w = qvtest::runQuatview(
      {"--export-paraview", out, scene.sessionPath, "--size", size, "--fps", std::to_string(kFps)});
  ASSERT_EQ(w.exitCode, 0) << w.out;
  const std::string mine = dir.file("quatview-frames");
  const auto q = qvtest::runQuatview({"--batch", "--session", scene.sessionPath, "--size", size,
                                      "--fps", std::to_string(kFps), "--export-frames", mine});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  const auto r = runPvbatch("", {}, (fs::path(out) / qv::kParaViewScriptName).string(), {});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);

  const std::size_t count = expectedFrames(scene).size();
  std::vector<Mask> reference;
  for (std::size_t i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    const std::string path = (fs::path(mine) / name).string();
    ASSERT_TRUE(fs::exists(path)) << path;
    reference.push_back(maskOnGradient(readPng(path), options()));
  }
  double mean = 0.0;
  const double minAgree = checkFrames((fs::path(out) / "frames").string(), reference, false, mean);
  report("quatview --export-frames vs pvbatch", 0.0, minAgree, mean);
}

TEST(ParaViewExport, PvccLoadsIntoParaView) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  CameraState c;
  c.qRot = qv::quatFromAxisAngle(glm::normalize(Vec3(0.3, -1.0, 0.2)), 2.1);
  c.center = Vec3(0.5, -1.25, 2.0);
  c.zEye = 7.3;
  c.t = Vec3(0.1, -0.2, -1.1);
  c.viewAngle = 41.5;
  c.parallel = true;
  const std::string pvcc = dir.file("view.pvcc");
  qv::exportParaViewCamera(c, pvcc);

  // ParaView's own reader, into a view that has something to show.
  const std::string loader = dir.file("load_pvcc.py");
  qvtest::writeText(loader, R"PY(import json, sys
from paraview import servermanager
import paraview.simple as pv
view = pv.CreateView("RenderView")
pv.Show(pv.Sphere(), view)
pv.Render(view)
reader = servermanager.vtkSMCameraConfigurationReader()
reader.SetRenderViewProxy(view.SMProxy)
ok = reader.ReadConfiguration(sys.argv[1])
pv.Render(view)
cam = view.GetActiveCamera()
with open(sys.argv[2], "w") as f:
    json.dump({"ok": bool(ok), "position": list(cam.GetPosition()),
               "focal_point": list(cam.GetFocalPoint()), "view_up": list(cam.GetViewUp()),
               "view_angle": cam.GetViewAngle(), "parallel": bool(cam.GetParallelProjection()),
               "parallel_scale": cam.GetParallelScale(),
               "center_of_rotation": list(view.CenterOfRotation)}, f)
)PY");
  const std::string result = dir.file("loaded.json");
  const auto r = runPvbatch("", {}, loader, {pvcc, result});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);
  const json got = readJsonFile(result);
  ASSERT_TRUE(got.value("ok", false)) << got.dump();
  Expected e{c, qv::cameraFrame(c), {}};
  std::string what;
  const double err = cameraError(got, e, what);
  EXPECT_LE(err, 1e-12) << what;
  EXPECT_LE(glm::length(vec3(got.at("center_of_rotation")) - c.center), 1e-15);
  std::cout << "[paraview] pvcc round trip: max camera error " << err << std::endl;
}

// A session that sweeps a section plane (issue 18): pvbatch clips with the
// same plane (a Clip filter in each mesh's own coordinates), so its frames
// have quatview's silhouettes.
TEST(ParaViewExport, AClippedSessionHasQuatviewsSilhouettes) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  Scene scene = makeScene(dir);
  Session s = scene.session;
  s.keyframes[0].clip = qv::makeSectionPlane(Vec3(-0.3, 0.0, 0.0), Vec3(1.0, 0.0, 0.2));
  s.keyframes[1].clip = qv::makeSectionPlane(Vec3(0.4, 0.1, 0.0), Vec3(0.2, 1.0, 0.0));
  s.keyframes[2].clip = qv::makeSectionPlane(Vec3(0.0, 0.0, 0.0), Vec3(0.0, 0.3, -1.0));
  s.meshes = qv::resolveMeshPaths(scene.session, scene.sessionPath);
  const std::string sessionPath = dir.file("session/clipped.json");
  qv::saveSession(s, sessionPath);
  const std::string size = std::to_string(kWidth) + "x" + std::to_string(kHeight);
  const std::string out = dir.file("clipped-export");
  const auto w = qvtest::runQuatview(
      {"--export-paraview", out, sessionPath, "--size", size, "--fps", std::to_string(kFps)});
  ASSERT_EQ(w.exitCode, 0) << w.out;
  const std::string mine = dir.file("clipped-frames");
  const auto q = qvtest::runQuatview({"--batch", "--session", sessionPath, "--size", size, "--fps",
                                      std::to_string(kFps), "--export-frames", mine});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  const auto r = runPvbatch("", {}, (fs::path(out) / qv::kParaViewScriptName).string(), {});
  ASSERT_EQ(r.exitCode, 0) << tail(r.out);
  std::vector<Mask> reference;
  const std::size_t count = expectedFrames(scene).size();
  for (std::size_t i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    reference.push_back(maskOnGradient(readPng((fs::path(mine) / name).string()), options()));
  }
  // The plane cuts: the clipped frames cover less than the whole meshes do.
  const std::vector<Mask> whole = quatviewMasks(scene, expectedFrames(scene));
  for (std::size_t i = 0; i < count; ++i) {
    EXPECT_LT(coverage(reference[i]), 0.95 * coverage(whole[i])) << "frame " << i;
  }
  double mean = 0.0;
  const double minAgree = checkFrames((fs::path(out) / "frames").string(), reference, false, mean);
  report("clipped session: quatview --export-frames vs pvbatch", 0.0, minAgree, mean);
}

namespace {

// The first frame of a session as quatview's --export-frames renders it and
// as the exported script renders it under pvbatch, at 400x300 and 1 fps,
// with `extra` given to both (e.g. --clip).
struct FramePair {
  Image mine, theirs;
  std::string script;
};
FramePair firstFrames(const TempDir& dir, const std::string& session,
                      const std::vector<std::string>& extra = {}) {
  FramePair f;
  const std::string out = dir.file("export");
  std::vector<std::string> args = {"--export-paraview", out,     session, "--size",
                                   "400x300",           "--fps", "1"};
  args.insert(args.end(), extra.begin(), extra.end());
  auto q = qvtest::runQuatview(args);
  EXPECT_EQ(q.exitCode, 0) << q.out;
  const std::string mine = dir.file("mine");
  args = {"--batch", "--session", session,           "--size", "400x300",
          "--fps",   "1",         "--export-frames", mine};
  args.insert(args.end(), extra.begin(), extra.end());
  q = qvtest::runQuatview(args);
  EXPECT_EQ(q.exitCode, 0) << q.out;
  f.script = (fs::path(out) / qv::kParaViewScriptName).string();
  const auto r = runPvbatch("", {}, f.script, {});
  EXPECT_EQ(r.exitCode, 0) << tail(r.out);
  f.mine = readPng((fs::path(mine) / "frame_00000.png").string());
  f.theirs = readPng((fs::path(out) / "frames" / "frame_00000.png").string());
  return f;
}

} // namespace

// A session that colours a mesh by a field (issue 15): ParaView's frame
// shows the same colours at the field's two ends and in its middle as
// quatview's --export-frames (same control points, range and lighting).
TEST(ParaViewExport, AColouredSessionHasQuatviewsColours) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  const std::string mesh = dir.file("ramp.ply");
  qvtest::writeText(mesh, qvtest::rampPly());
  const std::string session = dir.file("coloured.json");
  auto q = qvtest::runQuatview({"--batch", mesh, "--color-by", "t", "--colormap", "coolwarm",
                                "--range", "0,1", "--orbit", "1", "--save-session", session});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  const FramePair frames = firstFrames(dir, session);
  const Image& a = frames.mine;
  const Image& b = frames.theirs;
  ASSERT_EQ(a.width, b.width);
  // The square's left and right edges on the middle row, from quatview's
  // frame (the background there is grey, the ends blue and red).
  const int y = a.height / 2;
  int first = -1, last = -1;
  for (int x = 0; x < a.width * 3 / 4; ++x) {
    const unsigned char* p = a.at(x, y);
    if (std::abs(p[0] - p[2]) > 40) {
      first = first < 0 ? x : first;
      last = x;
    }
  }
  ASSERT_GT(last - first, 80) << "no coloured square in quatview's frame";
  double worst = 0.0;
  for (const int x : {first + 3, (first + last) / 2, last - 3}) {
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::fabs(double(a.at(x, y)[c]) - double(b.at(x, y)[c])));
    }
  }
  std::printf("[paraview] coloured session: largest channel difference at the ends and middle "
              "%.0f/255\n",
              worst);
  EXPECT_LE(worst, 12.0) << "quatview and ParaView colour the field differently";
}

// Issue 30: a volume is handed to ParaView as its grid, so the script's Clip
// of it is solid as quatview's section: at the cut (z = 0, the upper half
// taken away, seen from above), ParaView's frame shows the colours of the
// field there, as quatview's does, and not those of the block's top face
// (the field grows with z, so the top would be lighter).
TEST(ParaViewExport, ASolidSectionOfAVolumeHasQuatviewsColours) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  const std::string grid = dir.file("block.vtu");
  qvtest::writeTetraBlock(grid, [](double x, double, double z) { return 10 * x + 5 * z; });
  const std::string session = dir.file("cut.json");
  const std::string clip = "0,0,0,0,0,-1";
  auto q = qvtest::runQuatview({"--batch", grid, "--color-by", "temperature", "--range", "-15,15",
                                "--orbit", "1", "--save-session", session});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  const FramePair frames = firstFrames(dir, session, {"--clip", clip});
  EXPECT_NE(qvtest::readText(frames.script).find(".vtu"), std::string::npos)
      << "the script does not read the grid";
  const Image& a = frames.mine;
  const Image& b = frames.theirs;
  ASSERT_EQ(a.width, b.width);
  const int y = a.height / 2;
  // The middle of the cut shows value 0: the middle of viridis.
  const qv::Rgb mid = qv::colormapColor(*qv::findColormap("viridis"), 0.5);
  const unsigned char* centre = a.at(a.width / 2, y);
  EXPECT_NEAR(centre[0], 255 * mid.r, 8);
  EXPECT_NEAR(centre[1], 255 * mid.g, 8);
  EXPECT_NEAR(centre[2], 255 * mid.b, 8);
  double worst = 0.0;
  for (const int dx : {-60, -30, 0, 30, 60}) {
    for (int c = 0; c < 3; ++c) {
      worst = std::max(worst, std::fabs(double(a.at(a.width / 2 + dx, y)[c]) -
                                        double(b.at(a.width / 2 + dx, y)[c])));
    }
  }
  std::printf("[paraview] solid section: largest channel difference across the cut %.0f/255\n",
              worst);
  EXPECT_LE(worst, 12.0) << "ParaView's Clip of the grid and quatview's cut differ";
}

namespace {

// The first and last column of row y that is not the background (the
// gradient is vertical: the row's first pixel is background).
std::pair<int, int> objectColumns(const Image& im, int y) {
  int first = -1, last = -1;
  const unsigned char* bg = im.at(0, y);
  for (int x = 0; x < im.width; ++x) {
    const unsigned char* p = im.at(x, y);
    if (std::abs(p[0] - bg[0]) + std::abs(p[1] - bg[1]) + std::abs(p[2] - bg[2]) > 30) {
      first = first < 0 ? x : first;
      last = x;
    }
  }
  return {first, last};
}

} // namespace

// quatview's Show only (--threshold, kept in the session) is ParaView's
// Threshold in the script: material 2 of a two-material block (x >= 0) is
// drawn alone in both, the same part of the frame.
TEST(ParaViewExport, AThresholdedVolumeShowsTheSameMaterial) {
  QV_REQUIRE_PARAVIEW(false);
  TempDir dir;
  const std::string grid = dir.file("block.vtu");
  qvtest::writeTetraBlock(grid, [](double x, double, double) { return x; });
  const std::string session = dir.file("material.json");
  auto q = qvtest::runQuatview(
      {"--batch", grid, "--threshold", "mat,2,2", "--orbit", "1", "--save-session", session});
  ASSERT_EQ(q.exitCode, 0) << q.out;
  EXPECT_NE(qvtest::readText(session).find("\"threshold\""), std::string::npos)
      << "the session keeps the threshold";
  const FramePair frames = firstFrames(dir, session);
  EXPECT_NE(qvtest::readText(frames.script).find("THRESHOLDS = {\n    0: (b\"mat\", 2, 2)"),
            std::string::npos)
      << "the script does not threshold the grid";
  const int y = frames.mine.height / 2;
  const auto mine = objectColumns(frames.mine, y);
  const auto theirs = objectColumns(frames.theirs, y);
  std::printf("[paraview] threshold: quatview columns %d..%d, ParaView %d..%d\n", mine.first,
              mine.second, theirs.first, theirs.second);
  ASSERT_GE(mine.first, 0) << "quatview drew nothing";
  EXPECT_NEAR(mine.first, theirs.first, 3);
  EXPECT_NEAR(mine.second, theirs.second, 3);
}
