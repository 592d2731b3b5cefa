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
// This file: the script and camera file as text, no ParaView needed.
#include "ParaViewHarness.h"
#include "SceneMeshes.h"
#include "fields/ScaleTicks.h"
#include "meshio/MeshLoader.h"
#include "scene/SceneColoring.h"

#include <gtest/gtest.h>

using namespace qvpv;

TEST(ParaViewExport, FrameRuleIsQuatviewsExporters) {
  // i = 0 .. floor(length * fps), length one cycle.
  EXPECT_EQ(qv::exportFrameCount(threeKeys(qv::CycleMode::Once), 30.0), 76);
  EXPECT_EQ(qv::exportFrameCount(threeKeys(qv::CycleMode::Repeat), 30.0), 76);
  EXPECT_EQ(qv::exportFrameCount(threeKeys(qv::CycleMode::PingPong), 30.0), 151);
  EXPECT_EQ(qv::exportFrameCount(threeKeys(qv::CycleMode::Once), 7.0), 18); // 17.5 -> 17
  EXPECT_EQ(qv::exportFrameCount(Session{}, 30.0), 0);
  EXPECT_DOUBLE_EQ(qv::exportFrameTime(45, 30.0), 1.5);

  // The script lists exactly those frames.
  TempDir dir;
  Session s = threeKeys(qv::CycleMode::PingPong);
  qv::ParaViewExportOptions o;
  o.fps = 4.0;
  const std::string text = qv::paraViewScript(s, dir.file("s.json"), dir.file("out"), o);
  const auto begin = text.find("FRAMES = [\n");
  const auto end = text.find("\n]\n", begin);
  ASSERT_NE(begin, std::string::npos);
  ASSERT_NE(end, std::string::npos);
  const std::string block = text.substr(begin, end - begin);
  EXPECT_EQ(std::count(block.begin(), block.end(), '\n'), qv::exportFrameCount(s, 4.0));
}

TEST(ParaViewExport, ScriptHasRelativePathsAndFullPrecision) {
  TempDir dir;
  const Scene scene = makeScene(dir);
  qv::exportParaViewScript(scene.session, scene.sessionPath, scene.exportDir, options());
  const std::string text =
      qvtest::readText((fs::path(scene.exportDir) / qv::kParaViewScriptName).string());
  EXPECT_NE(text.find("(b\"torus\", b\"../../meshes/torus.ply\")"), std::string::npos) << text;
  EXPECT_NE(text.find("(b\"ball\", b\"../../meshes/ball.ply\")"), std::string::npos);
  EXPECT_EQ(text.find(dir.path().string() + "/meshes"), std::string::npos)
      << "mesh paths must be relative";
  // Frame 0's eye is (0, 0, 5); frame 1's comes with 17 significant digits.
  const auto expected = expectedFrames(scene);
  EXPECT_NE(text.find("(0, 0, [0, 0, 5], [0, 0, 0], [0, 1, 0], 30, 0, "), std::string::npos);
  char eye[64];
  std::snprintf(eye, sizeof eye, "[%.17g, ", expected[1].frame.eye.x);
  EXPECT_NE(text.find(eye), std::string::npos) << eye;
  // The torus moves (one entry per frame of the first segment, then it holds);
  // the ball never does.
  EXPECT_NE(
      text.find("    1: [\n        (0, [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]),\n    ],"),
      std::string::npos);
  // Rewriting works (atomic replace).
  qv::exportParaViewScript(scene.session, scene.sessionPath, scene.exportDir, options());
  EXPECT_EQ(qvtest::readText((fs::path(scene.exportDir) / qv::kParaViewScriptName).string()), text);
}

TEST(ParaViewExport, RefusesWhatParaViewCannotRender) {
  TempDir dir;
  Session s = threeKeys(qv::CycleMode::Once);
  const std::string out = dir.file("out");
  EXPECT_THROW(qv::exportParaViewScript(Session{}, dir.file("s.json"), out, {}),
               std::invalid_argument);
  s.meshes = {{"cow", "cow.off"}};
  s.meshes[0].id = 1;
  try {
    qv::exportParaViewScript(s, dir.file("s.json"), out, {});
    ADD_FAILURE() << "an OFF mesh was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cow.off"), std::string::npos) << e.what();
  }
  s.meshes = {{"cow", "cow.PLY"}};
  s.meshes[0].id = 1;
  qv::ParaViewExportOptions o;
  o.width = 0;
  EXPECT_THROW(qv::exportParaViewScript(s, dir.file("s.json"), out, o), std::invalid_argument);
  o = {};
  o.fps = 0.0;
  EXPECT_THROW(qv::exportParaViewScript(s, dir.file("s.json"), out, o), std::invalid_argument);
  EXPECT_FALSE(fs::exists(out)) << "nothing is written for a refused export";

  // A folder that cannot be made: the error names it.
  qvtest::writeText(dir.file("plain-file"), "x");
  const std::string bad = dir.file("plain-file/sub");
  try {
    qv::exportParaViewScript(s, dir.file("s.json"), bad, {});
    ADD_FAILURE() << "exported into a file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
  try {
    qv::exportParaViewCamera(CameraState{}, dir.file("missing/view.pvcc"));
    ADD_FAILURE() << "wrote into a missing folder";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("view.pvcc"), std::string::npos) << e.what();
  }
}

TEST(ParaViewExport, PvccHasParaViewsLayout) {
  CameraState c;
  c.center = Vec3(0.5, -1.25, 2.0);
  c.zEye = 3.0;
  c.t = Vec3(0.1, 0.2, 0.3);
  c.viewAngle = 40.0;
  c.parallel = true;
  const std::string x = qv::paraViewCameraConfiguration(c);
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\"?>\n<PVCameraConfiguration description=\"ParaView "
                    "camera configuration\" version=\"1.0\">\n  <Proxy group=\"views\" "
                    "type=\"RenderView\"",
                    0),
            0u)
      << x;
  for (const char* name : {"CameraPosition", "CameraFocalPoint", "CameraViewUp", "CenterOfRotation",
                           "CameraViewAngle", "CameraParallelScale", "CameraParallelProjection"}) {
    EXPECT_NE(x.find(std::string("<Property name=\"") + name + "\""), std::string::npos) << name;
  }
  EXPECT_NE(x.find("<Property name=\"CenterOfRotation\" id=\"1.CenterOfRotation\" "
                   "number_of_elements=\"3\">\n      <Element index=\"0\" value=\"0.5\"/>\n      "
                   "<Element index=\"1\" value=\"-1.25\"/>"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<Property name=\"CameraParallelProjection\" id=\"1.CameraParallelProjection\" "
                   "number_of_elements=\"1\">\n      <Element index=\"0\" value=\"1\"/>"),
            std::string::npos);
}

namespace {
// Three key frames of the generated trefoil alone (no file), saved at `path`.
void writeTrefoilSession(const std::string& path) {
  Session s = threeKeys(qv::CycleMode::Once);
  s.meshes.push_back({"trefoil", ""});
  s.meshes.back().generated = qv::kGeneratedTrefoil;
  s.meshes.back().id = 1;
  qv::saveSession(s, path);
}
} // namespace

// A session of the trefoil quatview makes (a batch run with no file saves
// one): ParaView cannot make it, so the command writes it as a PLY file
// beside the script and the script reads that.
TEST(ParaViewExport, TheMadeShapeIsWrittenBesideTheScript) {
  TempDir dir;
  writeTrefoilSession(dir.file("s.json"));
  const std::string out = dir.file("pv");
  const auto r = qvtest::runQuatview({"--export-paraview", out, dir.file("s.json")});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string ply = out + "/meshes/trefoil.ply";
  ASSERT_TRUE(fs::is_regular_file(ply)) << r.out;
  EXPECT_GT(qv::loadMesh(ply).mesh->n_faces(), 1000u);
  const std::string script = qvtest::readText(out + "/" + qv::kParaViewScriptName);
  EXPECT_NE(script.find("(b\"trefoil\", b\"meshes/trefoil.ply\")"), std::string::npos);
}

// --background reaches the script as it reaches a batch render.
TEST(ParaViewExport, TheCommandLinesBackgroundIsTheScripts) {
  TempDir dir;
  writeTrefoilSession(dir.file("s.json"));
  const auto r = qvtest::runQuatview(
      {"--export-paraview", dir.file("pv"), dir.file("s.json"), "--background", "white"});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string script = qvtest::readText(dir.file("pv/") + qv::kParaViewScriptName);
  EXPECT_NE(script.find("BACKGROUND_BOTTOM = [1, 1, 1]"), std::string::npos) << script;
  EXPECT_NE(script.find("BACKGROUND_TOP = [1, 1, 1]"), std::string::npos);
}

// ---- ParaView runs --------------------------------------------------------

TEST(ParaViewExport, CommandLineWritesScriptAndCamera) {
  TempDir dir;
  const Scene scene = makeScene(dir);
  const std::string out = dir.file("cli");
  const auto r = qvtest::runQuatview({"--export-paraview", out, scene.sessionPath, "--size",
                                      std::to_string(kWidth) + "x" + std::to_string(kHeight),
                                      "--fps", std::to_string(kFps)});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  EXPECT_NE(r.out.find("17 frames"), std::string::npos) << r.out;
  // Byte for byte what the library writes for the same session and options.
  EXPECT_EQ(qvtest::readText((fs::path(out) / qv::kParaViewScriptName).string()),
            qv::paraViewScript(scene.session, scene.sessionPath, out, options()));
  EXPECT_EQ(qvtest::readText((fs::path(out) / "start.pvcc").string()),
            qv::paraViewCameraConfiguration(scene.session.keyframes.front().camera));

  // Errors name the file and leave nothing behind.
  const std::string missing = dir.file("nope.json");
  const auto bad = qvtest::runQuatview({"--export-paraview", dir.file("bad"), missing});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_NE(bad.out.find(missing), std::string::npos) << bad.out;
  EXPECT_FALSE(fs::exists(dir.file("bad") + "/" + qv::kParaViewScriptName));
  Session noMesh = scene.session;
  noMesh.meshes.push_back({"gone", dir.file("meshes/gone.ply")});
  noMesh.meshes.back().id = 3;
  qv::saveSession(noMesh, dir.file("session/gone.json"));
  const auto gone =
      qvtest::runQuatview({"--export-paraview", dir.file("bad"), dir.file("session/gone.json")});
  EXPECT_EQ(gone.exitCode, 1);
  EXPECT_NE(gone.out.find("gone.ply"), std::string::npos) << gone.out;
}

// A session naming a file the script cannot read (a parallel grid here) gets
// its merged grid beside the script, with its arrays (so the script's Clip
// of it is solid).
TEST(ParaViewExport, AParallelGridGoesToParaViewAsItsMergedGrid) {
  TempDir dir;
  Scene scene = makeScene(dir);
  qvtest::writeText(
      dir.file("meshes/tet_0.vtu"),
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"4\" "
      "NumberOfCells=\"1\"><PointData><DataArray type=\"Float32\" Name=\"t\" "
      "format=\"ascii\">1 2 3 4</DataArray></PointData><Points><DataArray type=\"Float32\" "
      "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>"
      "<Cells><DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3"
      "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4</DataArray>"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray></Cells>"
      "</Piece></UnstructuredGrid></VTKFile>\n");
  qvtest::writeText(dir.file("meshes/tet.pvtu"),
                    "<VTKFile type=\"PUnstructuredGrid\"><PUnstructuredGrid>"
                    "<Piece Source=\"tet_0.vtu\"/></PUnstructuredGrid></VTKFile>\n");
  scene.session.meshes.push_back({"tet", dir.file("meshes/tet.pvtu")});
  scene.session.meshes.back().id = 3;
  qv::saveSession(scene.session, scene.sessionPath);
  const std::string out = dir.file("pv");
  const auto r = qvtest::runQuatview({"--export-paraview", out, scene.sessionPath});
  ASSERT_EQ(r.exitCode, 0) << r.out;
  const std::string script = qvtest::readText((fs::path(out) / qv::kParaViewScriptName).string());
  EXPECT_NE(script.find("meshes/tet.vtu"), std::string::npos);
  EXPECT_NE(script.find("torus.ply"), std::string::npos) << "a PLY is handed over as it is";
  const qv::LoadedMesh copy = qv::loadMesh(out + "/meshes/tet.vtu");
  EXPECT_EQ(copy.mesh->n_faces(), 4u);
  ASSERT_NE(copy.volume, nullptr) << "the grid, not its surface";
  ASSERT_NE(qv::findField(copy.fields, "t"), nullptr);
}

// The whole hand-off as a user does it: quatview writes the script, pvbatch
// renders it, and ParaView's frames show the meshes where quatview's own
// --export-frames shows them (both over the same gradient background).

// Issue 27, item 24: ParaView's bar had no title of quatview's and its
// labels were clipped; it now gets quatview's title and tick values.
TEST(ParaViewExport, TheColourBarGetsQuatviewsTitleAndTicks) {
  qv::Scene scene;
  qv::FieldArray disp;
  disp.name = "displacement";
  disp.components = 3;
  for (int v = 0; v < 8; ++v) {
    disp.values.insert(disp.values.end(), {0.0, 0.0, -100.0 + 40.0 * v});
  }
  const std::size_t i = qvtest::addWithArrays(scene, "cube", qvtest::makeCube(), {disp});
  qv::Coloring c;
  c.array = "displacement";
  c.component = 2;
  c.scalarBar = true;
  ASSERT_EQ(qv::setColoring(scene, i, c), "");
  qvtest::TempDir dir;
  const qv::ParaViewColoring pv = qv::writeParaViewColoring(scene, i, dir.file("c.vtp"));
  EXPECT_EQ(pv.title, "displacement Z");
  const qv::ColorScale scale = qv::colorScale(c, disp);
  std::vector<double> ticks;
  for (const qv::ScaleTick& t : qv::scaleTicks(scale, 7)) {
    ticks.push_back(std::stod(t.label));
  }
  EXPECT_EQ(pv.labelValues, ticks);
  EXPECT_EQ(ticks, (std::vector<double>{-100, -50, 0, 50, 100, 150}));
  const std::string script =
      qvtest::readText(std::string(QUATVIEW_SOURCE_DIR) + "/data/paraview/render_session.py");
  for (const char* setting : {"bar.HorizontalTitle = 1", "bar.CustomLabels = label_values",
                              "bar.RangeLabelFormat = \"%-.3g\""}) {
    EXPECT_NE(script.find(setting), std::string::npos) << setting;
  }
}
