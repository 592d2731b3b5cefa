// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// quatview's camera navigation: the quaternion virtual trackball of reference
// section 9.3. Its state is a qv::CameraState; the VTK camera is derived from
// it after every change, never read back.
#include "CommandRegistry.h"
#include "KeyBindings.h"
#include "RotationGesture.h"
#include "math/CameraState.h"
#include "math/ViewPreset.h"

#include <vtkInteractorStyle.h>

#include <functional>

namespace qv {
class PickLocators;
class TrackballTarget;
} // namespace qv

class vtkQuatviewTrackballStyle : public vtkInteractorStyle {
public:
  static vtkQuatviewTrackballStyle* New();
  // No semicolon after it: the macro ends in a member definition, and
  // -Wpedantic rejects the empty declaration; .clang-format knows it as a
  // statement macro, so it keeps its own line.
  vtkTypeMacro(vtkQuatviewTrackballStyle, vtkInteractorStyle)
  void PrintSelf(ostream& os, vtkIndent indent) override;

  // How a left drag rotates (NavigationMath.h); the reference's incremental
  // trackball by default. Choosing the turntable takes the view's up as the
  // axis it keeps vertical.
  void SetRotationMode(qv::RotationMode mode);
  qv::RotationMode GetRotationMode() const { return this->Rotation.mode(); }
  // The turn of an arrow key, degrees (default 15).
  vtkSetClampMacro(RotationStep, double, 0.01, 180.0);
  vtkGetMacro(RotationStep, double);
  // Seconds on a steady clock; tests replace it to drive timers at chosen
  // rates (nullptr: std::chrono::steady_clock).
  void SetClock(std::function<double()> clock) { this->Clock = std::move(clock); }

  // The trackball state; setting it updates the camera and renders.
  const qv::CameraState& GetCameraState() const { return this->State_; }
  void SetCameraState(const qv::CameraState& state);

  // Ball radius r in the projection (default 0.8).
  vtkSetClampMacro(BallRadius, double, 0.05, 10.0);
  vtkGetMacro(BallRadius, double);
  // Keep turning after a release while moving.
  void SetSpinEnabled(bool on);
  bool GetSpinEnabled() const { return this->SpinEnabled; }
  bool IsSpinning() const { return this->Spinning; }
  // The interactor timer driving a spin or focus transition (-1: none).
  int GetAnimationTimerId() const { return this->AnimationTimerId; }
  // In playback the release-while-moving test cannot use the wall clock (the
  // log plays at full speed): a release right after a drag move spins, and
  // the recorded TimerEvent lines drive it exactly as they did live.
  void SetPlaybackMode(bool on) { this->PlaybackMode = on; }

  // The object the gestures move instead of the camera (object mode), or
  // nullptr for the camera. The style does not own it.
  void SetTarget(qv::TrackballTarget* target);
  qv::TrackballTarget* GetTarget() const { return this->Target; }

  // The view's cell locators for double-click focus (PickLocators.h); the
  // style does not own them.
  void SetPickLocators(qv::PickLocators* locators) { this->Locators = locators; }

  // Frame all visible props, keeping the orientation.
  void ResetView();
  void ApplyPreset(qv::ViewPreset preset);
  void SetParallelProjection(bool parallel);
  // An arrow key: turn by the rotation step as a drag in screen direction
  // (dx, dy) would, or roll by it (sign +1 counter-clockwise; none in
  // turntable mode). Each is one manipulation.
  void TurnByStep(double dx, double dy);
  void RollByStep(double sign);
  // Move L to a world point with a short eased transition (timer driven).
  void FocusOn(const qv::Vec3& point);

  void OnMouseMove() override;
  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnLeftButtonDoubleClick() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnChar() override;
  void OnKeyPress() override;
  void OnTimer() override;
  // The gestures, dispatched from OnMouseMove on VTK's State.
  void Rotate() override;
  void Pan() override;
  void Dolly() override;
  void Spin() override; // VTK's name for turning about the view axis: our roll
  // The view's commands by name (CommandRegistry.h): the style registers its
  // camera commands (reset_camera, view, toggle_projection, turn, roll);
  // ViewController, the window and batch register the rest. Keys run them
  // through the binding table.
  qv::CommandRegistry& GetCommands() { return this->Commands; }
  // Runs "name word ..."; a command nobody registered is a warning.
  bool RunCommand(const std::string& command);
  // Ctrl or Alt held: the key belongs to the window's shortcuts, not to a binding.
  bool ModifiedKey() const;

  // The camera applied from the state (also after the renderer changes).
  void ApplyCamera();

  static constexpr int kSpinIntervalMs = 16;
  static constexpr int kFocusTicks = 12;

protected:
  vtkQuatviewTrackballStyle();
  ~vtkQuatviewTrackballStyle() override;

private:
  const qv::GestureBinding* GestureOf(qv::MouseButton button) const; // with the modifiers held
  void StartGestureOf(qv::MouseButton button); // the gesture the binding table gives
  void StartGesture(int vtkState);             // VTKIS_ROTATE, VTKIS_PAN, VTKIS_DOLLY or VTKIS_SPIN
  void EndGesture();
  void StopAnimation(bool drawStill = true);
  void StartAnimationTimer();
  void AnimationStep();
  void ApplyZoom(double factor);
  void WheelStep(double factor);
  void EndWheelStep();
  double Now() const;
  void ApplyRotation(const qv::Quat& qInc);
  void Changed(); // camera or target moved: update, render, notify
  vtkRenderer* Ren();
  bool ViewSize(int& w, int& h);

  qv::CameraState State_;
  double BallRadius = 0.8;
  bool SpinEnabled = true;
  bool Spinning = false;
  bool PlaybackMode = false;
  qv::TrackballTarget* Target = nullptr;
  qv::PickLocators* Locators = nullptr;
  int LastPos[2] = {0, 0};
  qv::Vec3 LastBall{0, 0, 1};
  qv::RotationGesture Rotation; // the drag's increments and the spin's motion
  double RotationStep = 15.0;
  std::function<double()> Clock;
  double LastMoveTime = 0.0;
  double PrevMoveTime = 0.0;
  double MoveInterval = 1.0 / 60.0; // of the motion a spin continues
  double LastSpinTime = 0.0;
  bool LastEventWasDragMove = false;
  int AnimationTimerId = -1;
  // Eased focus transition.
  int FocusTick = 0;
  qv::FocusTransition Focus;
  qv::CommandRegistry Commands;

  vtkQuatviewTrackballStyle(const vtkQuatviewTrackballStyle&) = delete;
  void operator=(const vtkQuatviewTrackballStyle&) = delete;
};
