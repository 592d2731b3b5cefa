#pragma once
// quatview's camera navigation: the quaternion virtual trackball of reference
// section 9.3. Its state is a qv::CameraState; the VTK camera is derived from
// it after every change, never read back.
#include "math/CameraState.h"
#include "math/ViewPreset.h"

#include <vtkInteractorStyle.h>

namespace qv {
class TrackballTarget;
enum class KeyAction;
} // namespace qv

class vtkQuatviewTrackballStyle : public vtkInteractorStyle {
public:
  static vtkQuatviewTrackballStyle* New();
  // No semicolon after it: the macro ends in a member definition, and
  // -Wpedantic rejects the empty declaration; .clang-format knows it as a
  // statement macro, so it keeps its own line.
  vtkTypeMacro(vtkQuatviewTrackballStyle, vtkInteractorStyle)
  void PrintSelf(ostream& os, vtkIndent indent) override;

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

  // Frame all visible props, keeping the orientation.
  void ResetView();
  void ApplyPreset(qv::ViewPreset preset);
  void SetParallelProjection(bool parallel);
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
  // What a key of the binding table does (also for menus that mirror keys).
  void RunKeyAction(qv::KeyAction action);

  // The camera applied from the state (also after the renderer changes).
  void ApplyCamera();

  static constexpr int kSpinIntervalMs = 16;
  static constexpr int kFocusTicks = 12;

protected:
  vtkQuatviewTrackballStyle();
  ~vtkQuatviewTrackballStyle() override;

private:
  void StartGesture(int vtkState); // VTKIS_ROTATE, VTKIS_PAN or VTKIS_DOLLY
  void EndGesture();
  void StopAnimation();
  void StartAnimationTimer();
  void AnimationStep();
  void HandleRotate(int x, int y);
  void HandlePan(int x, int y);
  void HandleZoomDrag(int x, int y);
  void ApplyZoom(double factor);
  void EndWheelStep();
  void ApplyRotation(const qv::Quat& qInc);
  void Changed(); // camera or target moved: update, render, notify
  vtkRenderer* Ren();
  bool ViewSize(int& w, int& h);
  bool PickSurface(int x, int y, qv::Vec3& point);

  qv::CameraState State_;
  double BallRadius = 0.8;
  bool SpinEnabled = true;
  bool Spinning = false;
  bool PlaybackMode = false;
  qv::TrackballTarget* Target = nullptr;
  int LastPos[2] = {0, 0};
  qv::Vec3 LastBall{0, 0, 1};
  qv::Quat SpinIncrement{1, 0, 0, 0};
  double LastMoveTime = 0.0;
  bool LastEventWasDragMove = false;
  int AnimationTimerId = -1;
  // Eased focus transition.
  int FocusTick = 0;
  qv::CameraState FocusFrom, FocusTo;

  vtkQuatviewTrackballStyle(const vtkQuatviewTrackballStyle&) = delete;
  void operator=(const vtkQuatviewTrackballStyle&) = delete;
};
