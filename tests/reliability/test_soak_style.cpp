// SPDX-License-Identifier: BSD-3-Clause
// Soak test of the real camera style: 10^6 random mouse and key events
// through vtkQuatviewTrackballStyle on a view with a mesh, as a long day of
// use gives them (drags with every button and modifier, the wheel, double
// clicks, releases outside the view, reset and preset keys). Frames are not
// drawn (the interactor's rendering is off), so the run measures the style
// and the camera it derives, not llvmpipe. Memory must stay flat and the
// camera orthonormal all the way.
#include "OffscreenView.h"
#include "ViewController.h"
#include "math/Quaternion.h"
#include "mesh/Primitives.h"
#include "scene/Scene.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkMath.h>
#include <vtkRenderer.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <malloc.h>
#include <random>
#include <unistd.h>

#if defined(__SANITIZE_ADDRESS__)
#define QV_ASAN 1
#endif

namespace {

double residentMiB() {
  ::malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return static_cast<double>(resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) /
         (1024.0 * 1024.0);
}

// How far the VTK camera is from an orthonormal frame.
double cameraError(vtkCamera* cam) {
  double dir[3], up[3];
  cam->GetDirectionOfProjection(dir);
  cam->GetViewUp(up);
  const double e = std::max({std::abs(vtkMath::Norm(dir) - 1.0), std::abs(vtkMath::Norm(up) - 1.0),
                             std::abs(vtkMath::Dot(dir, up))});
  return std::isfinite(e) ? e : 1e300;
}

TEST(SoakStyle, MillionEventsKeepMemoryFlatAndTheCameraOrthonormal) {
  constexpr int kW = 320, kH = 240;
  qv::Scene scene;
  scene.add("knot", "", "generated", qv::makeTrefoilKnot());
  qv::OffscreenView view(kW, kH);
  view.controller().syncScene(scene);
  vtkGenericRenderWindowInteractor* in = view.interactor();
  in->EnableRenderOff();
  auto* style = view.controller().style();
  vtkCamera* cam = view.controller().renderer()->GetActiveCamera();

  std::mt19937_64 rng(1234567);
  std::uniform_int_distribution<int> pick(0, 999);
  std::uniform_real_distribution<double> step(-6.0, 6.0);
  std::uniform_int_distribution<int> anyX(-50, kW + 50), anyY(-50, kH + 50);
  const unsigned long presses[] = {vtkCommand::LeftButtonPressEvent,
                                   vtkCommand::RightButtonPressEvent,
                                   vtkCommand::MiddleButtonPressEvent};
  const unsigned long releases[] = {vtkCommand::LeftButtonReleaseEvent,
                                    vtkCommand::RightButtonReleaseEvent,
                                    vtkCommand::MiddleButtonReleaseEvent};
  const char keys[] = {'r', 'x', 'Y', 'z', 'i', 'o'};
  int x = kW / 2, y = kH / 2, button = -1;
  double worst = 0.0, worstQ = 0.0;
  auto send = [&](unsigned long event, int ctrl, int shift, char key = 0) {
    const char sym[2] = {key, 0};
    in->SetEventInformation(x, y, ctrl, shift, key, 0, key ? sym : nullptr);
    in->InvokeEvent(event, nullptr);
  };
  auto run = [&](int events) {
    for (int i = 0; i < events; ++i) {
      const int r = pick(rng);
      if (button < 0 && r < 20) { // a press starts a drag
        button = r % 3;
        send(presses[button], r % 7 == 0, r % 5 == 0);
      } else if (button >= 0 && r < 15) {
        send(releases[button], 0, 0);
        button = -1;
      } else if (r < 22) {
        send(r % 2 ? vtkCommand::MouseWheelForwardEvent : vtkCommand::MouseWheelBackwardEvent, 0,
             0);
      } else if (r < 23) {
        const char k = keys[static_cast<std::size_t>(r + i) % sizeof keys];
        send(vtkCommand::KeyPressEvent, 0, 0, k);
        send(vtkCommand::CharEvent, 0, 0, k);
      } else {
        if (r < 30) { // a jump, also outside the view
          x = anyX(rng);
          y = anyY(rng);
        } else {
          x += static_cast<int>(step(rng));
          y += static_cast<int>(step(rng));
        }
        send(vtkCommand::MouseMoveEvent, 0, 0);
      }
      if (i % 64 == 0) {
        worst = std::max(worst, cameraError(cam));
        worstQ = std::max(worstQ, std::abs(qv::quatNorm(style->GetCameraState().qRot) - 1.0));
      }
    }
    if (button >= 0) {
      send(releases[button], 0, 0);
      button = -1;
    }
  };

  const auto start = std::chrono::steady_clock::now();
  run(50'000); // warm-up: caches, VTK's lazily built objects
  const double before = residentMiB();
  run(1'000'000);
  const double after = residentMiB();
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[          ] 1.05e6 events in " << secs << " s; resident " << before << " -> "
            << after << " MiB; worst camera error " << worst << ", | |q| - 1 | " << worstQ << "\n";
  EXPECT_LT(worst, 1e-9) << "the camera is no longer orthonormal";
  EXPECT_LT(worstQ, 1e-12);
  const qv::CameraState s = style->GetCameraState();
  EXPECT_TRUE(std::isfinite(s.zEye) && s.zEye > 0.0 && s.zEye + s.t.z > 0.0)
      << "zoom passed through L";
#ifndef QV_ASAN // ASan's quarantine holds freed memory on purpose; LeakSanitizer checks
  EXPECT_LT(after - before, 4.0) << "memory grew";
#endif
}

} // namespace
