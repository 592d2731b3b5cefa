// SPDX-License-Identifier: BSD-3-Clause
// A spin keeps the release speed per second, not per timer tick (issue:
// navigation): whatever rate the timer fires at, a second of spin turns by
// the same angle. In-process through the real interactor and style; only the
// style's clock is the test's, so the rates are exact.
#include "BatchHarness.h"
#include "OffscreenView.h"
#include "SceneRenderer.h"
#include "ViewController.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCommand.h>
#include <vtkGenericRenderWindowInteractor.h>

#include <cmath>
#include <gtest/gtest.h>

namespace {

// The angle a second of spin turns, with timer events `rate` times a second,
// after a release that moved 10 pixels in each of the last two 10 ms moves.
double spinAngleInOneSecond(int rate, qv::RotationMode mode, int moves = 3, int dy = 3) {
  qv::OffscreenView view{400, 300};
  vtkQuatviewTrackballStyle* style = view.controller().style();
  double now = 100.0;
  style->SetClock([&now] { return now; });
  style->SetRotationMode(mode);
  vtkGenericRenderWindowInteractor* in = view.interactor();
  auto send = [&](unsigned long event, int x, int y) {
    in->SetEventInformation(x, y, 0, 0, 0, 0, nullptr);
    in->InvokeEvent(event, nullptr);
  };
  now += 5.0; // long after anything before: a flick's interval is its own
  send(vtkCommand::LeftButtonPressEvent, 200, 150);
  for (int i = 1; i <= moves; ++i) {
    now += 0.01;
    send(vtkCommand::MouseMoveEvent, 200 + 10 * i, 150 + dy * i);
  }
  now += 0.005;
  send(vtkCommand::LeftButtonReleaseEvent, 200 + 10 * moves, 150 + dy * moves);
  EXPECT_TRUE(style->IsSpinning());
  const qv::Quat atRelease = style->GetCameraState().qRot;
  int timerId = style->GetAnimationTimerId();
  for (int i = 0; i < rate; ++i) {
    now += 1.0 / rate;
    in->InvokeEvent(vtkCommand::TimerEvent, &timerId);
    timerId = style->GetAnimationTimerId();
  }
  return qv::quatAngle(qv::quatMul(qv::quatConjugate(atRelease), style->GetCameraState().qRot));
}

} // namespace

TEST(SpinTiming, ASecondOfSpinTurnsAlikeAtTenAndAHundredTimerEvents) {
  QV_REQUIRE_DISPLAY();
  for (auto mode : {qv::RotationMode::Incremental, qv::RotationMode::Anchored}) {
    const double slow = spinAngleInOneSecond(10, mode);
    const double fast = spinAngleInOneSecond(100, mode);
    EXPECT_GT(slow, 0.1) << qv::rotationModeName(mode); // it spun, and fast enough to tell
    EXPECT_NEAR(slow, fast, 1e-9) << qv::rotationModeName(mode);
  }
}

TEST(SpinTiming, TheSpinSpeedIsTheReleaseSpeed) {
  QV_REQUIRE_DISPLAY();
  // The last move, (220,156) to (230,159), turned by this ball angle in
  // 10 ms: a second of spin turns 100 times that (folded into [0, pi], as a
  // rotation's angle is).
  const double step = qv::quatAngle(qv::trackballIncrement(qv::projectToBall(220, 156, 400, 300),
                                                           qv::projectToBall(230, 159, 400, 300)));
  const double turned = std::fmod(100.0 * step, 2 * qv::kPi);
  const double expected = turned > qv::kPi ? 2 * qv::kPi - turned : turned;
  EXPECT_NEAR(spinAngleInOneSecond(60, qv::RotationMode::Incremental), expected, 1e-9);
  // A flick of one move: its own 10 ms, not the time since an older gesture.
  const double one = qv::quatAngle(qv::trackballIncrement(qv::projectToBall(200, 150, 400, 300),
                                                          qv::projectToBall(210, 153, 400, 300)));
  const double t1 = std::fmod(100.0 * one, 2 * qv::kPi);
  EXPECT_NEAR(spinAngleInOneSecond(60, qv::RotationMode::Incremental, 1),
              t1 > qv::kPi ? 2 * qv::kPi - t1 : t1, 1e-9);
}

TEST(SpinTiming, TurntableSpinsAboutItsUpAxisAtTheReleaseSpeed) {
  QV_REQUIRE_DISPLAY();
  const double slow = spinAngleInOneSecond(10, qv::RotationMode::Turntable);
  const double fast = spinAngleInOneSecond(100, qv::RotationMode::Turntable);
  EXPECT_GT(slow, 0.1);
  EXPECT_NEAR(slow, fast, 1e-6); // elevation and azimuth compose, not commute: close, not exact
}

TEST(SpinTiming, ATurntableSpinThatReachesAPoleStops) {
  QV_REQUIRE_DISPLAY();
  qv::OffscreenView view{400, 300};
  vtkQuatviewTrackballStyle* style = view.controller().style();
  double now = 100.0;
  style->SetClock([&now] { return now; });
  style->SetRotationMode(qv::RotationMode::Turntable);
  vtkGenericRenderWindowInteractor* in = view.interactor();
  auto send = [&](unsigned long event, int x, int y) {
    in->SetEventInformation(x, y, 0, 0, 0, 0, nullptr);
    in->InvokeEvent(event, nullptr);
  };
  // A vertical flick: elevation only, towards a pole.
  send(vtkCommand::LeftButtonPressEvent, 200, 100);
  now += 0.01;
  send(vtkCommand::MouseMoveEvent, 200, 130);
  now += 0.005;
  send(vtkCommand::LeftButtonReleaseEvent, 200, 130);
  ASSERT_TRUE(style->IsSpinning());
  for (int i = 0; i < 120 && style->IsSpinning(); ++i) {
    int timer = style->GetAnimationTimerId();
    now += 1.0 / 60;
    in->InvokeEvent(vtkCommand::TimerEvent, &timer);
  }
  EXPECT_FALSE(style->IsSpinning()) << "a spin with nothing left to turn kept running";
  EXPECT_FALSE(view.controller().sceneRenderer().interacting());
}
