// SPDX-License-Identifier: BSD-3-Clause
#include "vtkQuatviewTrackballStyle.h"

#include "CameraCommands.h"
#include "QuatviewEvents.h"
#include "SurfacePick.h"
#include "TrackballTarget.h"
#include "math/NavigationMath.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"

#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkQuatviewTrackballStyle);

namespace {
double nowSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}
// A release counts as "while moving" if the last drag move was this recent.
constexpr double kSpinReleaseWindow = 0.1;
// The interval of the motion a spin continues, and the longest step of a spin
// frame: a stalled frame catches up, but never by more than this.
constexpr double kMinMoveInterval = 1.0 / 240.0;
constexpr double kMaxSpinStep = 0.25;
// Wheel steps zoom by this factor, like ParaView's and f3d's feel.
constexpr double kWheelFactor = 0.9;
} // namespace

vtkQuatviewTrackballStyle::vtkQuatviewTrackballStyle() {
  this->UseTimers = 0;
  qv::addCameraCommands(this->Commands, *this);
}

vtkQuatviewTrackballStyle::~vtkQuatviewTrackballStyle() = default;

void vtkQuatviewTrackballStyle::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  const auto& s = this->State_;
  os << indent << "QRot: " << s.qRot.x << " " << s.qRot.y << " " << s.qRot.z << " " << s.qRot.w
     << "\n";
  os << indent << "Center: " << s.center.x << " " << s.center.y << " " << s.center.z << "\n";
  os << indent << "ZEye: " << s.zEye << "\n";
  os << indent << "T: " << s.t.x << " " << s.t.y << " " << s.t.z << "\n";
  os << indent << "BallRadius: " << this->BallRadius << "\n";
  os << indent << "SpinEnabled: " << this->SpinEnabled << "\n";
  os << indent << "Spinning: " << this->Spinning << "\n";
  os << indent << "RotationMode: " << qv::rotationModeName(this->Rotation.mode()) << "\n";
  os << indent << "RotationStep: " << this->RotationStep << "\n";
}

void vtkQuatviewTrackballStyle::SetCameraState(const qv::CameraState& state) {
  this->State_ = state;
  // Kept bit for bit when already unit, so copied states compare equal.
  if (std::abs(qv::quatNorm(state.qRot) - 1.0) > 1e-14) {
    this->State_.qRot = qv::renormalize(state.qRot);
  }
  this->Changed();
}

double vtkQuatviewTrackballStyle::Now() const {
  return this->Clock ? this->Clock() : nowSeconds();
}

void vtkQuatviewTrackballStyle::SetRotationMode(qv::RotationMode mode) {
  this->EndGesture();
  this->StopAnimation();
  this->Rotation.setMode(mode);
  this->Rotation.takeUpAxisFrom(this->State_.qRot);
  this->Modified();
}

void vtkQuatviewTrackballStyle::SetSpinEnabled(bool on) {
  this->SpinEnabled = on;
  if (!on && this->Spinning) {
    this->StopAnimation();
  }
}

void vtkQuatviewTrackballStyle::SetTarget(qv::TrackballTarget* target) {
  this->EndGesture();
  this->StopAnimation();
  this->Target = target;
}

vtkRenderer* vtkQuatviewTrackballStyle::Ren() {
  if (!this->CurrentRenderer) {
    if (this->DefaultRenderer) {
      this->SetCurrentRenderer(this->DefaultRenderer);
    } else if (this->Interactor) {
      this->FindPokedRenderer(0, 0);
    }
  }
  return this->CurrentRenderer;
}

bool vtkQuatviewTrackballStyle::ViewSize(int& w, int& h) {
  vtkRenderer* ren = this->Ren();
  if (!ren) {
    return false;
  }
  const int* size = ren->GetSize();
  w = size[0];
  h = size[1];
  return w > 0 && h > 0;
}

void vtkQuatviewTrackballStyle::ApplyCamera() {
  vtkRenderer* ren = this->Ren();
  if (!ren) {
    return;
  }
  const qv::CameraFrame f = qv::cameraFrame(this->State_);
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(f.focal.x, f.focal.y, f.focal.z);
  cam->SetPosition(f.eye.x, f.eye.y, f.eye.z);
  cam->SetViewUp(f.up.x, f.up.y, f.up.z);
  cam->SetViewAngle(this->State_.viewAngle);
  cam->SetParallelProjection(this->State_.parallel);
  cam->SetParallelScale(f.parallelScale);
  ren->ResetCameraClippingRange();
}

void vtkQuatviewTrackballStyle::Changed() {
  if (!this->Target) {
    this->ApplyCamera();
    this->InvokeEvent(qv::CameraChangedEvent);
  } else {
    this->InvokeEvent(qv::ObjectChangedEvent);
  }
  if (this->Interactor) {
    this->Interactor->Render();
  }
}

// One state machine, VTK's own: Start*/End* set this->State (VTKIS_ROTATE,
// VTKIS_PAN, VTKIS_DOLLY) and fire Start/EndInteractionEvent; OnMouseMove
// dispatches on it to Rotate(), Pan() and Dolly(), as
// vtkInteractorStyleTrackballCamera does.
void vtkQuatviewTrackballStyle::StartGesture(int vtkState) {
  this->StopAnimation(false); // the gesture draws the next frame
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  this->LastPos[0] = pos[0];
  this->LastPos[1] = pos[1];
  this->LastEventWasDragMove = false;
  int w = 0, h = 0;
  if (this->ViewSize(w, h)) {
    const int* origin = this->CurrentRenderer->GetOrigin();
    this->LastBall =
        qv::projectToBall(pos[0] - origin[0], pos[1] - origin[1], w, h, this->BallRadius);
  }
  if (this->Target) {
    this->Target->beginDrag(pos[0], pos[1]);
  }
  this->LastMoveTime = this->PrevMoveTime = this->Now(); // a flick's interval is its own
  if (!this->Target) {
    this->Rotation.followView(this->State_.qRot);
  }
  // An object's increments start from its pose at the press (the identity).
  this->Rotation.begin(this->Target ? qv::quatIdentity() : this->State_.qRot, this->LastBall,
                       pos[0], pos[1], this->Target != nullptr);
  switch (vtkState) {
  case VTKIS_ROTATE:
    this->StartRotate();
    break;
  case VTKIS_PAN:
    this->StartPan();
    break;
  case VTKIS_DOLLY:
    this->StartDolly();
    break;
  case VTKIS_SPIN:
    this->StartSpin();
    break;
  default:
    break;
  }
}

void vtkQuatviewTrackballStyle::EndGesture() {
  switch (this->State) {
  case VTKIS_ROTATE:
    this->EndRotate();
    break;
  case VTKIS_PAN:
    this->EndPan();
    break;
  case VTKIS_DOLLY:
    this->EndDolly();
    break;
  case VTKIS_SPIN:
    this->EndSpin();
    break;
  default:
    return; // no gesture
  }
  if (this->Target) {
    this->Target->endDrag();
  }
  this->InvokeEvent(qv::InteractionEndedEvent);
}

void vtkQuatviewTrackballStyle::OnMouseMove() {
  if (!this->Interactor) {
    return;
  }
  switch (this->State) {
  case VTKIS_ROTATE:
    this->Rotate();
    break;
  case VTKIS_PAN:
    this->Pan();
    break;
  case VTKIS_DOLLY:
    this->Dolly();
    break;
  case VTKIS_SPIN:
    this->Spin();
    break;
  default:
    this->LastEventWasDragMove = false;
    return;
  }
  const int* pos = this->Interactor->GetEventPosition();
  this->LastPos[0] = pos[0];
  this->LastPos[1] = pos[1];
  this->PrevMoveTime = this->LastMoveTime;
  this->LastMoveTime = this->Now();
  this->LastEventWasDragMove = true;
}

void vtkQuatviewTrackballStyle::Spin() {
  int w = 0, h = 0;
  if (!this->ViewSize(w, h)) {
    return;
  }
  // The scene turns with the cursor about the view's centre.
  const int* pos = this->Interactor->GetEventPosition();
  const int* origin = this->CurrentRenderer->GetOrigin();
  const double cx = origin[0] + w / 2.0, cy = origin[1] + h / 2.0;
  this->ApplyRotation(qv::rollIncrement(
      qv::sweptAngle(cx, cy, this->LastPos[0], this->LastPos[1], pos[0], pos[1])));
}

void vtkQuatviewTrackballStyle::Rotate() {
  int w = 0, h = 0;
  if (!this->ViewSize(w, h)) {
    return;
  }
  const int x = this->Interactor->GetEventPosition()[0],
            y = this->Interactor->GetEventPosition()[1];
  const int* origin = this->CurrentRenderer->GetOrigin();
  const qv::Vec3 v2 = qv::projectToBall(x - origin[0], y - origin[1], w, h, this->BallRadius);
  this->LastBall = v2;
  this->ApplyRotation(this->Rotation.move(v2, x, y, h));
}

void vtkQuatviewTrackballStyle::ApplyRotation(const qv::Quat& qInc) {
  if (this->Target) {
    this->Target->rotate(qInc);
  } else {
    this->State_.qRot = qv::applyIncrement(this->State_.qRot, qInc); // q_rot := q_rot q_inc (9.3)
  }
  this->Changed();
}

void vtkQuatviewTrackballStyle::Pan() {
  int w = 0, h = 0;
  if (!this->ViewSize(w, h)) {
    return;
  }
  const int* pos = this->Interactor->GetEventPosition();
  const double dx = pos[0] - this->LastPos[0], dy = pos[1] - this->LastPos[1];
  if (this->Target) {
    this->Target->pan(dx, dy);
  } else {
    this->State_ = qv::pan(this->State_, dx, dy, h);
  }
  this->Changed();
}

void vtkQuatviewTrackballStyle::Dolly() {
  int w = 0, h = 0;
  if (!this->ViewSize(w, h)) {
    return;
  }
  this->ApplyZoom(
      qv::zoomFactorForDrag(this->Interactor->GetEventPosition()[1] - this->LastPos[1], h));
}

void vtkQuatviewTrackballStyle::ApplyZoom(double factor) {
  if (this->Target) {
    this->Target->zoom(factor);
  } else {
    this->State_ = qv::zoom(this->State_, factor);
  }
  this->Changed();
}

void vtkQuatviewTrackballStyle::OnLeftButtonDown() {
  if (!this->Interactor) {
    return;
  }
  if (this->Interactor->GetRepeatCount() > 0) {
    this->OnLeftButtonDoubleClick(); // Qt's adapter reports a double click as a repeat
    return;
  }
  this->StartGestureOf(qv::MouseButton::Left);
}

const qv::GestureBinding* vtkQuatviewTrackballStyle::GestureOf(qv::MouseButton button) const {
  return qv::findGestureBinding(button, this->Interactor->GetShiftKey() != 0,
                                this->Interactor->GetControlKey() != 0,
                                this->Interactor->GetAltKey() != 0);
}

void vtkQuatviewTrackballStyle::StartGestureOf(qv::MouseButton button) {
  const qv::GestureBinding* g = this->Interactor ? this->GestureOf(button) : nullptr;
  if (!g || g->gesture == qv::Gesture::Orbit) {
    return; // a click, not a drag
  }
  using G = qv::Gesture;
  // A roll would tilt the turntable's up axis: there the drag rotates.
  const bool roll = g->gesture == G::Roll && this->Rotation.mode() != qv::RotationMode::Turntable;
  const bool zoom = g->gesture == G::Zoom || g->gesture == G::ZoomToCursor;
  this->StartGesture(roll                   ? VTKIS_SPIN
                     : g->gesture == G::Pan ? VTKIS_PAN
                     : zoom                 ? VTKIS_DOLLY
                                            : VTKIS_ROTATE);
}

void vtkQuatviewTrackballStyle::OnLeftButtonUp() {
  const bool wasRotating = this->State == VTKIS_ROTATE;
  const double now = this->Now();
  const bool moving = this->PlaybackMode ? this->LastEventWasDragMove
                                         : (this->LastEventWasDragMove &&
                                            now - this->LastMoveTime < kSpinReleaseWindow);
  this->EndGesture();
  if (wasRotating && moving && this->SpinEnabled && this->Rotation.hasMotion()) {
    // The spin keeps the release speed per second: the last move's motion
    // over the time it took (in playback, one replayed TimerEvent per move).
    this->MoveInterval =
        std::clamp(this->LastMoveTime - this->PrevMoveTime, kMinMoveInterval, kSpinReleaseWindow);
    this->LastSpinTime = now;
    this->Spinning = true;
    // Live, a spin's frames are interaction frames: a big mesh spins with its
    // proxy, so the frame a click lands in is cheap and the spin stops at
    // once. A replayed log keeps full frames (its pictures are compared).
    if (!this->PlaybackMode) {
      this->InvokeEvent(vtkCommand::StartInteractionEvent);
    }
    this->StartAnimationTimer();
  }
}

void vtkQuatviewTrackballStyle::OnMiddleButtonDown() {
  this->StartGestureOf(qv::MouseButton::Middle);
}
void vtkQuatviewTrackballStyle::OnMiddleButtonUp() {
  this->EndGesture();
}
void vtkQuatviewTrackballStyle::OnRightButtonDown() {
  this->StartGestureOf(qv::MouseButton::Right);
}
void vtkQuatviewTrackballStyle::OnRightButtonUp() {
  this->EndGesture();
}

void vtkQuatviewTrackballStyle::OnMouseWheelForward() {
  this->WheelStep(kWheelFactor);
}

void vtkQuatviewTrackballStyle::OnMouseWheelBackward() {
  this->WheelStep(1.0 / kWheelFactor);
}

void vtkQuatviewTrackballStyle::WheelStep(double factor) {
  this->StopAnimation(false); // the step draws the next frame
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  const qv::GestureBinding* g = this->GestureOf(qv::MouseButton::Wheel);
  int w = 0, h = 0;
  if (g && g->gesture == qv::Gesture::ZoomToCursor && !this->Target && this->ViewSize(w, h)) {
    // Towards the cursor: the point at L's depth under it stays there.
    const int* origin = this->CurrentRenderer->GetOrigin();
    this->State_ = qv::zoomTowards(this->State_, factor, pos[0] - origin[0] - w / 2.0,
                                   pos[1] - origin[1] - h / 2.0, h);
    this->Changed();
  } else {
    this->ApplyZoom(factor);
  }
  this->EndWheelStep();
}

void vtkQuatviewTrackballStyle::EndWheelStep() {
  if (this->Target) {
    this->Target->endDrag(); // each wheel step is one manipulation
  }
  this->InvokeEvent(qv::InteractionEndedEvent);
}

void vtkQuatviewTrackballStyle::OnLeftButtonDoubleClick() {
  this->StopAnimation(false); // the focus transition draws
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  const qv::GestureBinding* g = this->GestureOf(qv::MouseButton::DoubleClick);
  if (!g || g->gesture != qv::Gesture::Orbit || this->Target) {
    return; // object mode: the camera is frozen
  }
  if (const auto hit = qv::pickSurface(this->Ren(), pos[0], pos[1], {}, this->Locators)) {
    this->FocusOn(hit->point);
  }
}

void vtkQuatviewTrackballStyle::FocusOn(const qv::Vec3& point) {
  this->Focus = qv::focusTransition(this->State_, point);
  this->FocusTick = 1;
  this->StartAnimationTimer();
}

void vtkQuatviewTrackballStyle::StartAnimationTimer() {
  // One shot, armed again after each frame (OnTimer): on a slow renderer a
  // repeating timer is due again the moment a frame ends, so frames run back
  // to back and a click waits behind them. Re-arming leaves the event loop
  // an interval to deliver input, and a click stops the spin at once.
  if (this->AnimationTimerId < 0 && this->Interactor) {
    this->AnimationTimerId = this->Interactor->CreateOneShotTimer(kSpinIntervalMs);
  }
}

void vtkQuatviewTrackballStyle::StopAnimation(bool drawStill) {
  if (this->Spinning && this->Target) {
    this->Target->endDrag(); // a spin of an object is part of its manipulation
  }
  if (this->Spinning && !this->PlaybackMode) {
    // The spin drew like a drag (the level-of-detail proxy); the still frame
    // is full resolution, unless a new gesture is about to draw anyway.
    this->InvokeEvent(vtkCommand::EndInteractionEvent);
    if (drawStill && this->Interactor) {
      this->Interactor->Render();
    }
  }
  this->Spinning = false;
  this->FocusTick = 0;
  this->Rotation.stop(); // q_inc := identity, the reference's way to stop a spin
  if (this->AnimationTimerId >= 0 && this->Interactor) {
    this->Interactor->DestroyTimer(this->AnimationTimerId);
  }
  this->AnimationTimerId = -1;
}

void vtkQuatviewTrackballStyle::OnTimer() {
  if (!this->PlaybackMode) {
    // Our one-shot has fired (the interactor drops it). In playback the log's
    // TimerEvent lines drive the animation and no real timer is armed again.
    this->AnimationTimerId = -1;
  }
  this->AnimationStep();
  if (!this->PlaybackMode && (this->Spinning || this->FocusTick > 0)) {
    this->StartAnimationTimer();
  }
}

void vtkQuatviewTrackballStyle::AnimationStep() {
  if (this->FocusTick > 0) {
    this->State_ = qv::focusAt(this->Focus, static_cast<double>(this->FocusTick) / kFocusTicks);
    this->Changed();
    if (++this->FocusTick > kFocusTicks) {
      this->StopAnimation();
    }
  } else if (this->Spinning) {
    // Replayed: each TimerEvent is the fixed 1/60 s a move took, so the same
    // increment again. Live: the motion scaled by the time since the last
    // frame, so a slow frame does not slow the spin.
    double fraction = 1.0;
    if (!this->PlaybackMode) {
      const double now = this->Now();
      fraction = std::clamp(now - this->LastSpinTime, 0.0, kMaxSpinStep) / this->MoveInterval;
      this->LastSpinTime = now;
    }
    const qv::Quat step = this->Rotation.spinStep(fraction);
    if (fraction > 0.0 && qv::quatAngle(step) < 1e-12) {
      this->StopAnimation(); // nothing left to turn: a turntable spin stopped at a pole
      return;
    }
    this->ApplyRotation(step);
  }
}

void vtkQuatviewTrackballStyle::ResetView() {
  vtkRenderer* ren = this->Ren();
  if (!ren) {
    return;
  }
  double b[6];
  ren->ComputeVisiblePropBounds(b);
  qv::Vec3 center;
  double radius = 1.0;
  qv::boundingSphere(b, center, radius);
  int w = 1, h = 1;
  this->ViewSize(w, h);
  this->State_ =
      qv::fitSphere(this->State_, center, radius, static_cast<double>(w) / std::max(1, h));
  this->Changed();
}

void vtkQuatviewTrackballStyle::ApplyPreset(qv::ViewPreset preset) {
  this->StopAnimation();
  this->State_.qRot = qv::presetOrientation(preset);
  this->Rotation.takeUpAxisFrom(this->State_.qRot);
  this->ResetView();
}

void vtkQuatviewTrackballStyle::SetParallelProjection(bool parallel) {
  this->State_.parallel = parallel;
  this->Changed();
}

void vtkQuatviewTrackballStyle::OnKeyPress() {
  // Any key stops a spin or a focus transition.
  this->StopAnimation();
  const char* sym = this->Interactor ? this->Interactor->GetKeySym() : nullptr;
  // A key with Ctrl or Alt is the window's (Ctrl+Shift+Z is redo, not the
  // view from -Z): no binding of the view acts on it.
  if (!sym || this->ModifiedKey()) {
    return;
  }
  // Keys without a character (arrows, Esc) come from the binding table too.
  const qv::KeySymBinding* binding =
      qv::findKeySymBinding(sym, this->Interactor->GetShiftKey() != 0);
  if (binding && (!this->Target || binding->inObjectMode)) {
    const int* pos = this->Interactor->GetEventPosition();
    this->FindPokedRenderer(pos[0], pos[1]);
    this->RunCommand(binding->command);
  }
}

void vtkQuatviewTrackballStyle::OnChar() {
  // Keys come from one table (KeyBindings.h). VTK's default bindings (e/q
  // quit, 3 stereo, p pick, w/s, j/t, f, u) are deliberately not inherited:
  // a key the table does not name does nothing.
  if (!this->Interactor || this->ModifiedKey()) {
    return;
  }
  const int* pos = this->Interactor->GetEventPosition();
  this->FindPokedRenderer(pos[0], pos[1]);
  const qv::KeyBinding* binding = qv::findKeyBinding(this->Interactor->GetKeyCode());
  if (!binding || (this->Target && !binding->inObjectMode)) {
    return; // object mode: the camera is frozen, keys included
  }
  this->RunCommand(binding->command);
}

bool vtkQuatviewTrackballStyle::ModifiedKey() const {
  return this->Interactor &&
         (this->Interactor->GetControlKey() != 0 || this->Interactor->GetAltKey() != 0);
}

bool vtkQuatviewTrackballStyle::RunCommand(const std::string& command) {
  if (this->Commands.run(command)) {
    return true;
  }
  vtkWarningMacro(<< "no command '" << command << "' in this view");
  return false;
}

void vtkQuatviewTrackballStyle::TurnByStep(double dx, double dy) {
  const double angle = this->RotationStep * qv::kPi / 180.0;
  qv::Quat inc;
  if (this->Target) {
    inc = qv::screenTurnIncrement(dx, dy, angle); // an object turns in view space
  } else {
    this->Rotation.followView(this->State_.qRot);
    inc = this->Rotation.turn(this->State_.qRot, dx, dy, angle);
  }
  this->ApplyRotation(inc);
  this->EndWheelStep(); // each key press is one manipulation
}

void vtkQuatviewTrackballStyle::RollByStep(double sign) {
  if (this->Rotation.mode() == qv::RotationMode::Turntable) {
    return; // the turntable keeps its up axis vertical: no roll (as Alt+drag)
  }
  this->ApplyRotation(qv::rollIncrement(sign * this->RotationStep * qv::kPi / 180.0));
  this->EndWheelStep();
}
