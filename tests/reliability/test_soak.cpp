// SPDX-License-Identifier: BSD-3-Clause
// Soak tests: long runs of what a session does all day must neither grow
// memory nor drift numerically.
//   - 20 meshes opened one after another (load, convert to VTK, drop);
//   - 10^6 trackball increments through the pure math;
//   - a 10-minute replay (18000 samples at 30 fps) of a 20-key-frame session.
// Memory is the resident set from /proc/self/statm, measured after a warm-up
// and after malloc_trim(0), so freed memory the allocator keeps cached does
// not count; a leak does. Under AddressSanitizer (whose quarantine holds
// freed memory on purpose) the bounds are not checked; LeakSanitizer is.
#include "BatchHarness.h"
#include "TestShapes.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "mesh/MeshBridge.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"
#include "session/Session.h"
#include "session/SessionInterpolation.h"

#include <vtkPolyData.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <malloc.h>
#include <random>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define QV_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define QV_ASAN 1
#endif
#endif

namespace {

constexpr double kMiB = 1024.0 * 1024.0;

// Resident memory in bytes, after giving freed memory back to the system.
double residentBytes() {
  ::malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE));
}

void expectFlat(double before, double after, double boundMiB, const char* what) {
  const double growth = (after - before) / kMiB;
  std::cout << "[          ] " << what << ": resident " << before / kMiB << " MiB -> "
            << after / kMiB << " MiB (growth " << growth << " MiB, bound " << boundMiB << " MiB)\n";
#ifdef QV_ASAN
  std::cout << "[          ] AddressSanitizer build: bound not checked (LeakSanitizer is)\n";
#else
  EXPECT_LT(growth, boundMiB) << what << ": memory grew";
#endif
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

// ---- meshes ----

TEST(Soak, TwentyMeshesKeepMemoryFlat) {
  qvtest::TempDir tmp;
  // 20k vertices and faces: a loaded mesh and its polydata take a few MiB
  // (measured below), so a leak of them per load would pass the bound.
#ifdef QV_ASAN
  qv::PolyMesh torus = qvtest::makeTorus(100, 60, 1.0, 0.3); // the bound is not checked: stay fast
#else
  qv::PolyMesh torus = qvtest::makeTorus(200, 100, 1.0, 0.3);
#endif
  const std::size_t faces = torus.n_faces();
  std::vector<std::string> files;
  for (const std::string& ext : qv::supportedMeshExtensions()) {
    if (!qv::isWritableMeshExtension(ext)) {
      continue; // .vtk and .vtu are read only
    }
    files.push_back(tmp.file("torus." + ext));
    qv::saveMesh(torus, files.back());
  }
  torus = qv::PolyMesh();
  const auto openOne = [&](const std::string& file) {
    qv::LoadedMesh loaded = qv::loadMesh(file);
    const auto polyData = qv::toPolyData(*loaded.mesh);
    const std::size_t expected = qv::meshExtension(file) == "stl" ? 2 * faces : faces;
    EXPECT_EQ(loaded.mesh->n_faces(), expected) << file;
    EXPECT_EQ(polyData->GetNumberOfPolys(), static_cast<vtkIdType>(expected)) << file;
  };
  const auto start = std::chrono::steady_clock::now();
  for (const std::string& f : files) { // warm-up: each reader once
    openOne(f);
  }
  const double before = residentBytes();
  double peak = before;
  for (int i = 0; i < 20; ++i) {
    openOne(files[static_cast<std::size_t>(i) % files.size()]);
    peak = std::max(peak, residentBytes());
  }
  const double after = residentBytes();
  {
    // What one open mesh holds: the test could see it leak 20 times.
    qv::LoadedMesh held = qv::loadMesh(files[2]);
    const auto polyData = qv::toPolyData(*held.mesh);
    const double holding = (residentBytes() - after) / kMiB;
    std::cout << "[          ] one open mesh and its polydata: " << holding << " MiB\n";
#ifndef QV_ASAN
    EXPECT_GT(20.0 * holding, 20.0) << "the mesh is too small for the bound to catch a leak";
#endif
  }
  std::cout << "[          ] 25 loads of " << faces << " faces in " << seconds(start)
            << " s; peak growth " << (peak - before) / kMiB << " MiB\n";
  expectFlat(before, after, 20.0, "20 meshes opened and dropped");
}

// ---- the trackball ----

struct FrameError {
  double norm = 0.0;       // | |q|^2 - 1 |
  double up = 0.0;         // | |up| - 1 |
  double view = 0.0;       // | |E - L| / d - 1 |
  double orthogonal = 0.0; // |up . view direction|
  double basis = 0.0;      // the rotation matrix against orthonormality
};

void measure(const qv::CameraState& s, FrameError& e) {
  e.norm = std::max(e.norm, std::abs(qv::quatNorm(s.qRot) - 1.0));
  const qv::CameraFrame f = qv::cameraFrame(s);
  const qv::Vec3 view = (f.eye - f.focal) / f.distance;
  e.up = std::max(e.up, std::abs(glm::length(f.up) - 1.0));
  e.view = std::max(e.view, std::abs(glm::length(view) - 1.0));
  e.orthogonal = std::max(e.orthogonal, std::abs(glm::dot(f.up, view)));
  const qv::Mat3 r = qv::quatToMatrix(s.qRot);
  const qv::Mat3 gram = glm::transpose(r) * r;
  for (int c = 0; c < 3; ++c) {
    for (int k = 0; k < 3; ++k) {
      e.basis = std::max(e.basis, std::abs(gram[c][k] - (c == k ? 1.0 : 0.0)));
    }
  }
  if (!std::isfinite(f.eye.x + f.eye.y + f.eye.z + f.up.x + f.up.y + f.up.z)) {
    e.norm = std::numeric_limits<double>::infinity();
  }
}

TEST(Soak, MillionTrackballIncrementsStayOrthonormal) {
  std::mt19937_64 rng(20240917);
  std::uniform_real_distribution<double> px(-200.0, 1000.0), py(-200.0, 800.0);
  std::uniform_real_distribution<double> small(-3.0, 3.0), wobble(-1e-7, 1e-7);
  qv::CameraState s;
  s.center = qv::Vec3(0.5, -1.0, 2.0);
  s.zEye = 7.0;
  s.t = qv::Vec3(0.3, -0.2, -1.5);
  FrameError worst;
  double x = 400.0, y = 300.0;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 1'000'000; ++i) {
    // Mostly small drags as a mouse makes them, sometimes a jump anywhere
    // (also outside the view), sometimes no motion at all.
    double nx = x + small(rng), ny = y + small(rng);
    if (i % 97 == 0) {
      nx = px(rng);
      ny = py(rng);
    } else if (i % 89 == 0) {
      nx = x;
      ny = y;
    }
    const qv::Vec3 v1 = qv::projectToBall(x, y, 800, 600);
    const qv::Vec3 v2 = qv::projectToBall(nx, ny, 800, 600);
    qv::Quat inc = qv::trackballIncrement(v1, v2);
    if (i % 13 == 0) { // an increment that is not quite unit, as sums of floats give
      inc = qv::Quat(inc.w + wobble(rng), inc.x + wobble(rng), inc.y, inc.z);
    }
    s.qRot = qv::applyIncrement(s.qRot, inc);
    measure(s, worst);
    x = std::clamp(nx, -200.0, 1000.0);
    y = std::clamp(ny, -200.0, 800.0);
  }
  std::cout << "[          ] 10^6 increments in " << seconds(start) << " s; worst: |q|^2-1 "
            << worst.norm << ", up " << worst.up << ", view " << worst.view << ", up.view "
            << worst.orthogonal << ", R^T R - I " << worst.basis << "\n";
  EXPECT_LT(worst.norm, 1e-12);
  EXPECT_LT(worst.up, 1e-12);
  EXPECT_LT(worst.view, 1e-12);
  EXPECT_LT(worst.orthogonal, 1e-12);
  EXPECT_LT(worst.basis, 1e-12);
}

// ---- a long session replay ----

qv::Session twentyKeyframes() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), gap(0.2, 3.0);
  const qv::Interpolation modes[] = {qv::Interpolation::Smooth, qv::Interpolation::Smooth,
                                     qv::Interpolation::Linear, qv::Interpolation::Constant};
  const qv::Ease eases[] = {qv::Ease::None, qv::Ease::In, qv::Ease::Out, qv::Ease::InOut};
  qv::Session s;
  s.cycle = qv::CycleMode::Repeat;
  s.closed = true;
  s.closingDuration = 1.5;
  double time = 0.0;
  for (int i = 0; i < 20; ++i) {
    qv::Keyframe k;
    k.time = time;
    time += (i == 9) ? 0.0 : gap(rng); // one jump (two key frames at one time)
    k.camera.qRot =
        qv::quatFromAxisAngle(qv::Vec3(unit(rng), unit(rng), unit(rng) + 2.0), 3.0 * unit(rng));
    k.camera.center = qv::Vec3(unit(rng), unit(rng), unit(rng));
    k.camera.zEye = 4.0 + 3.0 * unit(rng);
    k.camera.t = qv::Vec3(unit(rng), unit(rng), -1.0 + unit(rng));
    k.camera.viewAngle = 30.0 + 10.0 * unit(rng);
    k.camera.parallel = i % 7 == 3;
    k.interpolation = modes[i % 4];
    k.ease = eases[(i / 4) % 4];
    qv::Mat4 rigid = glm::mat4_cast(qv::quatFromAxisAngle(qv::Vec3(0, 0, 1), 0.3 * i));
    rigid[3] = qv::Vec4(unit(rng), unit(rng), unit(rng), 1.0);
    k.objects[1] = rigid;
    k.objects[2] = qv::Mat4(1.0 + 0.1 * i);
    if (i % 3 == 0) {
      k.objects[3] = qv::Mat4(1.0);
    }
    qv::addKeyframe(s, k);
  }
  qv::validateSession(s);
  return s;
}

bool finite(const qv::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

TEST(Soak, TenMinuteSessionReplay) {
  const qv::Session s = twentyKeyframes();
  ASSERT_EQ(s.keyframes.size(), 20u);
  constexpr int kFps = 30;
  constexpr int kSamples = 600 * kFps; // 10 minutes
  std::size_t bad = 0;
  double worstNorm = 0.0;
  std::string firstBad;
  const auto check = [&](int i) {
    const double t = qv::localTime(s, static_cast<double>(i) / kFps);
    const qv::SessionSample sample = qv::sample(s, t);
    const qv::CameraState& c = sample.camera;
    const double norm = std::abs(qv::quatNorm(c.qRot) - 1.0);
    worstNorm = std::max(worstNorm, norm);
    const qv::CameraFrame f = qv::cameraFrame(c);
    bool ok = std::isfinite(norm) && norm < 1e-12 && finite(c.center) && finite(c.t) &&
              std::isfinite(c.zEye) && c.zEye > 0.0 && c.zEye + c.t.z > 0.0 &&
              std::isfinite(c.viewAngle) && c.viewAngle > 0.0 && c.viewAngle < 180.0 &&
              finite(f.eye) && finite(f.focal) && finite(f.up);
    for (const auto& [name, m] : sample.objects) {
      for (int col = 0; col < 4; ++col) {
        ok = ok && std::isfinite(m[col].x + m[col].y + m[col].z + m[col].w);
      }
    }
    if (!ok && bad++ == 0) {
      firstBad = "sample " + std::to_string(i) + " (t = " + std::to_string(t) + ")";
    }
  };
  const auto start = std::chrono::steady_clock::now();
  constexpr int kWarmUp = 1000;
  for (int i = 0; i < kWarmUp; ++i) {
    check(i);
  }
  const double before = residentBytes();
  for (int i = kWarmUp; i <= kSamples; ++i) {
    check(i);
  }
  const double after = residentBytes();
  std::cout << "[          ] " << kSamples + 1 << " samples over " << qv::sessionDuration(s)
            << " s of session, repeated, in " << seconds(start) << " s; worst | |q|^2 - 1 | "
            << worstNorm << "\n";
  EXPECT_EQ(bad, 0u) << "first bad: " << firstBad;
  expectFlat(before, after, 4.0, "10-minute replay");
}

} // namespace
