// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The ParaView hand-off tests' harness: the scene, quatview's expected
// cameras and silhouettes, and running pvbatch (test_paraview_*.cpp).
#include "BatchHarness.h"
#include "TestShapes.h"
#include "math/CameraState.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "math/Transforms.h"
#include "mesh/MeshBridge.h"
#include "mesh/Primitives.h"
#include "meshio/MeshWriter.h"
#include "paraview/ParaViewExport.h"
#include "session/Session.h"
#include "session/SessionInterpolation.h"
#include "session/SessionJson.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkImageData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <gtest/gtest.h>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace qvpv {
namespace fs = std::filesystem;
using nlohmann::json;
using qv::CameraFrame;
using qv::CameraState;
using qv::Mat4;
using qv::Session;
using qv::Vec3;

using qv::kPi;
using qvtest::TempDir;
constexpr int kWidth = 240;
constexpr int kHeight = 180;
constexpr double kFps = 8.0;
constexpr double kCameraTolerance = 1e-6;   // relative
constexpr double kMaskAgreement = 0.98;     // of the pixels, every frame
constexpr int kPvbatchTimeoutSeconds = 150; // a hung MPI job must not hang the suite

// ---- the scene ------------------------------------------------------------

struct Scene {
  std::string sessionPath;
  std::string exportDir;
  Session session; // as loaded back from the file
  std::vector<std::string> names;
  std::vector<vtkSmartPointer<vtkPolyData>> polys;
};

// Two meshes in their own folder, the session in another, the export in a
// third, so the script's relative paths have to climb.
inline Scene makeScene(const TempDir& dir) {
  fs::create_directories(dir.path() / "meshes");
  fs::create_directories(dir.path() / "session");
  const qv::PolyMesh torus = qvtest::makeTorus(48, 24, 1.0, 0.35);
  const qv::PolyMesh ball = qvtest::makeSphere(32, 16, 0.5);
  qv::saveMesh(torus, dir.file("meshes/torus.ply"));
  qv::saveMesh(ball, dir.file("meshes/ball.ply"));

  Session s;
  s.cycle = qv::CycleMode::Once;
  s.fps = kFps;
  s.meshes = {{"torus", dir.file("meshes/torus.ply")}, {"ball", dir.file("meshes/ball.ply")}};
  s.meshes[0].id = 1;
  s.meshes[1].id = 2;

  qv::Keyframe k0;
  k0.time = 0.0;
  k0.camera.zEye = 5.0;
  k0.camera.viewAngle = 30.0;
  k0.objects[1] = Mat4(1.0);

  qv::Keyframe k1;
  k1.time = 1.0;
  k1.camera.qRot = qv::quatFromAxisAngle(glm::normalize(Vec3(0.0, 1.0, 0.3)), kPi / 3.0);
  k1.camera.zEye = 5.0;
  k1.camera.t = Vec3(0.2, -0.1, -0.8);
  k1.camera.viewAngle = 35.0;
  k1.camera.parallel = true; // the segment 1 -> 2 is parallel
  k1.objects[1] = qv::compose(qv::translation(Vec3(0.6, 0.3, -0.2)), qv::rotationX(0.7));

  qv::Keyframe k2;
  k2.time = 2.0;
  k2.camera.qRot = qv::quatFromAxisAngle(glm::normalize(Vec3(1.0, 1.0, 0.0)), 110.0 * kPi / 180.0);
  k2.camera.center = Vec3(0.1, 0.0, 0.0);
  k2.camera.zEye = 5.0;
  k2.camera.t = Vec3(0.0, 0.0, 0.5);
  k2.camera.viewAngle = 25.0;
  k2.interpolation = qv::Interpolation::Linear;
  // No objects: the torus holds k1's matrix, the ball is never named (identity).

  s.keyframes = {k0, k1, k2};
  Scene scene;
  scene.sessionPath = dir.file("session/walk.json");
  scene.exportDir = dir.file("export/paraview");
  qv::saveSession(s, scene.sessionPath);
  scene.session = qv::loadSession(scene.sessionPath);
  scene.names = {"torus", "ball"};
  scene.polys = {qv::toPolyData(torus), qv::toPolyData(ball)};
  return scene;
}

inline qv::ParaViewExportOptions options() {
  qv::ParaViewExportOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.fps = kFps;
  return o;
}

// What quatview shows at frame i: its camera and the objects' matrices (an
// object the sample does not name keeps its matrix, identity at first).
struct Expected {
  CameraState state;
  CameraFrame frame;
  std::vector<Mat4> matrices;
};

inline std::vector<Expected> expectedFrames(const Scene& scene) {
  std::vector<Expected> out;
  std::vector<Mat4> current(scene.names.size(), Mat4(1.0));
  const int n = qv::exportFrameCount(scene.session, kFps);
  for (int i = 0; i < n; ++i) {
    const double t = qv::localTime(scene.session, qv::exportFrameTime(i, kFps));
    const qv::SessionSample s = qv::sample(scene.session, t);
    for (std::size_t m = 0; m < scene.names.size(); ++m) {
      if (auto it = s.objects.find(scene.session.meshes[m].id); it != s.objects.end()) {
        current[m] = it->second;
      }
    }
    out.push_back({s.camera, qv::cameraFrame(s.camera), current});
  }
  return out;
}

// ---- running ParaView -----------------------------------------------------

inline std::string paraviewPythonDir() {
  const char* env = std::getenv("QUATVIEW_PARAVIEW_DIR");
  const std::string root = env && *env ? env : "/opt/quatview-paraview";
  return root + "/usr/lib/python3/dist-packages";
}

inline bool onPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::string rest = path ? path : "";
  while (!rest.empty()) {
    const auto colon = rest.find(':');
    const std::string dir = rest.substr(0, colon);
    std::error_code ec;
    if (!dir.empty() && fs::exists(fs::path(dir) / program, ec)) {
      return true;
    }
    rest = colon == std::string::npos ? "" : rest.substr(colon + 1);
  }
  return false;
}

// Why ParaView cannot run here, or "".
inline std::string paraviewMissing(bool needMpi) {
  if (!onPath("pvbatch")) {
    return "pvbatch not found";
  }
  if (!fs::exists(fs::path(paraviewPythonDir()) / "paraview" / "simple.py")) {
    return "ParaView's Python modules are not in " + paraviewPythonDir();
  }
  if (needMpi && !onPath("mpiexec")) {
    return "mpiexec not found";
  }
  return "";
}

#define QV_REQUIRE_PARAVIEW(needMpi)                                                               \
  do {                                                                                             \
    QV_REQUIRE_DISPLAY();                                                                          \
    const std::string why = paraviewMissing(needMpi);                                              \
    if (!why.empty()) {                                                                            \
      if (std::getenv("QUATVIEW_REQUIRE_PARAVIEW")) {                                              \
        FAIL() << why << " but QUATVIEW_REQUIRE_PARAVIEW is set";                                  \
      }                                                                                            \
      GTEST_SKIP() << why << ": run scripts/setup-paraview.sh";                                    \
    }                                                                                              \
  } while (0)

// `launcher` is "" or the mpiexec prefix; pvbatch options, then the script and its options.
inline qvtest::RunResult runPvbatch(const std::string& launcher,
                                    const std::vector<std::string>& pvArgs,
                                    const std::string& script,
                                    const std::vector<std::string>& args) {
  std::string cmd = "PYTHONPATH=" + qvtest::shellQuote(paraviewPythonDir()) + " timeout " +
                    std::to_string(kPvbatchTimeoutSeconds) + " " + launcher + " pvbatch --dr";
  for (const auto& a : pvArgs) {
    cmd += " " + qvtest::shellQuote(a);
  }
  cmd += " " + qvtest::shellQuote(script);
  for (const auto& a : args) {
    cmd += " " + qvtest::shellQuote(a);
  }
  return qvtest::runShell(cmd);
}

inline std::string tail(const std::string& s, std::size_t n = 4000) {
  return s.size() > n ? "..." + s.substr(s.size() - n) : s;
}

inline const std::string kMpiexec = "mpiexec --allow-run-as-root --oversubscribe -n 2";

// ---- comparing cameras ----------------------------------------------------

inline Vec3 vec3(const json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

inline double relative(double a, double b) {
  return std::abs(a - b) / std::max(std::abs(b), 1e-300);
}

// The largest relative error of ParaView's camera against quatview's:
// points relative to the eye distance, directions (view direction, up) as
// unit vectors, angle and parallel scale relative.
inline double cameraError(const json& pv, const Expected& q, std::string& what) {
  const Vec3 eye = vec3(pv.at("position"));
  const Vec3 focal = vec3(pv.at("focal_point"));
  const Vec3 up = vec3(pv.at("view_up"));
  const double scale = std::max(q.frame.distance, glm::length(q.frame.eye));
  double worst = 0.0;
  auto take = [&](double e, const char* name) {
    if (e > worst) {
      worst = e;
      what = name;
    }
  };
  take(glm::length(eye - q.frame.eye) / scale, "position");
  take(glm::length(focal - q.frame.focal) / scale, "focal point");
  take(glm::length(glm::normalize(focal - eye) - glm::normalize(q.frame.focal - q.frame.eye)),
       "view direction");
  take(glm::length(glm::normalize(up) - q.frame.up), "view up");
  take(relative(pv.at("view_angle").get<double>(), q.state.viewAngle), "view angle");
  take(relative(pv.at("parallel_scale").get<double>(), q.frame.parallelScale), "parallel scale");
  if (pv.at("parallel").get<bool>() != q.state.parallel) {
    take(1.0, "parallel projection flag");
  }
  return worst;
}

// Checks one cameras document (or the union of the parts') against quatview;
// returns the largest error.
inline double checkCameras(const std::vector<json>& docs, const std::vector<Expected>& expected,
                           int expectedMpiRanks) {
  std::set<int> seen;
  double worst = 0.0;
  for (const json& doc : docs) {
    EXPECT_EQ(doc.at("format"), "quatview-paraview-cameras");
    EXPECT_EQ(doc.at("frame_count").get<int>(), static_cast<int>(expected.size()));
    EXPECT_EQ(doc.at("mpi_ranks").get<int>(), expectedMpiRanks);
    EXPECT_EQ(doc.at("size"), json::array({kWidth, kHeight}));
    for (const json& f : doc.at("frames")) {
      const int i = f.at("frame").get<int>();
      EXPECT_TRUE(seen.insert(i).second) << "frame " << i << " rendered twice";
      if (i < 0 || i >= static_cast<int>(expected.size())) {
        ADD_FAILURE() << "frame " << i << " out of range";
        continue;
      }
      EXPECT_DOUBLE_EQ(f.at("time").get<double>(), qv::exportFrameTime(i, kFps));
      std::string what;
      const double e = cameraError(f, expected[static_cast<std::size_t>(i)], what);
      EXPECT_LE(e, kCameraTolerance) << "frame " << i << ": " << what << " off by " << e;
      worst = std::max(worst, e);
    }
  }
  EXPECT_EQ(seen.size(), expected.size()) << "frames missing from the cameras";
  return worst;
}

// ---- silhouettes ----------------------------------------------------------

using Mask = std::vector<unsigned char>; // row 0 at the bottom (VTK's image order)

struct Image {
  int width = 0, height = 0, components = 0;
  std::vector<unsigned char> pixels;
  const unsigned char* at(int x, int y) const {
    return &pixels[(static_cast<std::size_t>(y) * width + x) * components];
  }
};

inline Image fromVtk(vtkImageData* data) {
  Image img;
  int dims[3];
  data->GetDimensions(dims);
  img.width = dims[0];
  img.height = dims[1];
  img.components = data->GetNumberOfScalarComponents();
  const auto* p = static_cast<const unsigned char*>(data->GetScalarPointer());
  img.pixels.assign(p, p + static_cast<std::size_t>(img.width) * img.height * img.components);
  return img;
}

inline Image readPng(const std::string& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return fromVtk(reader->GetOutput());
}

// Mesh where a pixel is not black.
inline Mask maskOnBlack(const Image& img) {
  Mask m(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      m[static_cast<std::size_t>(y) * img.width + x] = std::max({p[0], p[1], p[2]}) > 40;
    }
  }
  return m;
}

// Mesh where a pixel is not quatview's gradient: bottom colour at the bottom
// row, top colour at the top, linear in between.
inline Mask maskOnGradient(const Image& img, const qv::ParaViewExportOptions& o) {
  Mask m(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const double u = (y + 0.5) / img.height;
    const Vec3 bg = 255.0 * (o.backgroundBottom + u * (o.backgroundTop - o.backgroundBottom));
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      const double d =
          std::max({std::abs(p[0] - bg.x), std::abs(p[1] - bg.y), std::abs(p[2] - bg.z)});
      m[static_cast<std::size_t>(y) * img.width + x] = d > 3.0;
    }
  }
  return m;
}

inline double agreement(const Mask& a, const Mask& b) {
  if (a.size() != b.size() || a.empty()) {
    return 0.0;
  }
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    same += a[i] == b[i];
  }
  return static_cast<double>(same) / static_cast<double>(a.size());
}

inline double coverage(const Mask& m) {
  return static_cast<double>(std::count(m.begin(), m.end(), 1)) / static_cast<double>(m.size());
}

// The frames as quatview draws them, unlit white on black: the camera from
// cameraFrame (as vtkQuatviewTrackballStyle applies it) and each object's
// matrix as its actor's user matrix (as SceneRenderer does).
inline std::vector<Mask> quatviewMasks(const Scene& scene, const std::vector<Expected>& expected) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(kWidth, kHeight);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(0.0, 0.0, 0.0);
  window->AddRenderer(renderer);
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (const auto& poly : scene.polys) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    actor->GetProperty()->LightingOff();
    renderer->AddActor(actor);
    actors.push_back(actor);
  }
  std::vector<Mask> masks;
  for (const Expected& e : expected) {
    for (std::size_t m = 0; m < actors.size(); ++m) {
      const auto rows = qv::toRowMajor(e.matrices[m]);
      auto matrix = vtkSmartPointer<vtkMatrix4x4>::New();
      matrix->DeepCopy(rows.data());
      actors[m]->SetUserMatrix(matrix);
    }
    vtkCamera* cam = renderer->GetActiveCamera();
    cam->SetFocalPoint(e.frame.focal.x, e.frame.focal.y, e.frame.focal.z);
    cam->SetPosition(e.frame.eye.x, e.frame.eye.y, e.frame.eye.z);
    cam->SetViewUp(e.frame.up.x, e.frame.up.y, e.frame.up.z);
    cam->SetViewAngle(e.state.viewAngle);
    cam->SetParallelProjection(e.state.parallel);
    cam->SetParallelScale(e.frame.parallelScale);
    renderer->ResetCameraClippingRange();
    window->Render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->Update();
    masks.push_back(maskOnBlack(fromVtk(grab->GetOutput())));
  }
  return masks;
}

// The two masks side by side (ParaView left, quatview right) and ParaView's
// frame, into build/tests/failed/paraview/ (on failure, or always with
// QUATVIEW_PARAVIEW_KEEP=1); returns the folder.
inline std::string keepMasks(const std::string& frame, const Mask& pv, const Mask& qv) {
  const fs::path dir = fs::path(QUATVIEW_BINARY_DIR) / "tests" / "failed" / "paraview";
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string stem =
      std::string(info ? info->name() : "run") + "-" + fs::path(frame).stem().string();
  fs::create_directories(dir);
  fs::copy_file(frame, dir / (stem + ".png"), fs::copy_options::overwrite_existing);
  vtkNew<vtkImageData> img;
  img->SetDimensions(2 * kWidth, kHeight, 1);
  img->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* p = static_cast<unsigned char*>(img->GetScalarPointer());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::size_t k = static_cast<std::size_t>(y) * kWidth + x;
      p[static_cast<std::size_t>(y) * 2 * kWidth + x] = pv[k] ? 255 : 0;
      p[static_cast<std::size_t>(y) * 2 * kWidth + kWidth + x] = qv[k] ? 255 : 0;
    }
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(img);
  writer->SetFileName((dir / (stem + "-masks.png")).string().c_str());
  writer->Write();
  return dir.string();
}

// Every frame present at the right size; the silhouettes agree with quatview's.
// Returns the smallest agreement.
inline double checkFrames(const std::string& dir, const std::vector<Mask>& reference,
                          bool maskBackground, double& meanAgreement) {
  double worst = 1.0, sum = 0.0;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05zu.png", i);
    const std::string path = (fs::path(dir) / name).string();
    if (!fs::exists(path)) {
      ADD_FAILURE() << path << " missing";
      worst = 0.0;
      continue;
    }
    const Image img = readPng(path);
    EXPECT_EQ(img.width, kWidth) << path;
    EXPECT_EQ(img.height, kHeight) << path;
    if (img.width != kWidth || img.height != kHeight || img.components < 3) {
      worst = 0.0;
      continue;
    }
    const Mask mask = maskBackground ? maskOnBlack(img) : maskOnGradient(img, options());
    const double a = agreement(mask, reference[i]);
    const bool failed = a < kMaskAgreement;
    const std::string kept = failed || std::getenv("QUATVIEW_PARAVIEW_KEEP")
                                 ? keepMasks(path, mask, reference[i])
                                 : std::string();
    EXPECT_FALSE(failed) << path << ": silhouette agrees with quatview's on " << 100.0 * a
                         << "% of the pixels (at least " << 100.0 * kMaskAgreement
                         << "% expected); the masks are kept in " << kept;
    EXPECT_GT(coverage(reference[i]), 0.02) << "frame " << i << " shows almost nothing";
    worst = std::min(worst, a);
    sum += a;
  }
  char extra[32];
  std::snprintf(extra, sizeof extra, "frame_%05zu.png", reference.size());
  EXPECT_FALSE(fs::exists(fs::path(dir) / extra)) << "more frames than the session has";
  meanAgreement = reference.empty() ? 0.0 : sum / static_cast<double>(reference.size());
  return worst;
}

inline json readJsonFile(const std::string& path) {
  if (!fs::exists(path)) {
    ADD_FAILURE() << path << " missing";
    return json::object({{"frames", json::array()}});
  }
  return qvtest::readJson(path);
}

inline void report(const std::string& run, double cameraErr, double minAgree, double meanAgree) {
  std::cout << "[paraview] " << run << ": max camera error " << cameraErr
            << ", silhouette agreement min " << 100.0 * minAgree << "% mean " << 100.0 * meanAgree
            << "%" << std::endl;
  ::testing::Test::RecordProperty("max_camera_error", std::to_string(cameraErr));
  ::testing::Test::RecordProperty("min_mask_agreement", std::to_string(minAgree));
}

// ---- pure tests -----------------------------------------------------------

inline Session threeKeys(qv::CycleMode cycle) {
  Session s;
  s.cycle = cycle;
  for (double t : {0.0, 1.0, 2.5}) {
    qv::Keyframe k;
    k.time = t;
    s.keyframes.push_back(k);
  }
  return s;
}

} // namespace qvpv
