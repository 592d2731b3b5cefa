// SPDX-License-Identifier: BSD-3-Clause
// The mouse's gestures do what their rows in the binding table say
// (KeyBindings.h): each row is performed on a real style in an offscreen
// view and the camera's change is checked against the row's gesture. A row
// the style does not honour (or a gesture the style makes that its row does
// not name) fails here, not in the README's prose.
#include "KeyBindings.h"
#include "math/Quaternion.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkActor.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

namespace {

// What moved between two camera states.
struct Change {
  bool turned = false;         // q_rot
  bool looksElsewhere = false; // the view axis q_rot e_z
  bool panned = false;         // t_x, t_y
  bool zoomed = false;         // t_z
  bool movedCenter = false;    // L
};

bool differs(double a, double b) {
  return std::abs(a - b) > 1e-9;
}

Change changeBetween(const qv::CameraState& a, const qv::CameraState& b) {
  Change c;
  c.turned = std::abs(std::abs(glm::dot(a.qRot, b.qRot)) - 1.0) > 1e-12;
  const qv::Vec3 za = qv::rotate(a.qRot, qv::Vec3(0, 0, 1)),
                 zb = qv::rotate(b.qRot, qv::Vec3(0, 0, 1));
  c.looksElsewhere = glm::length(za - zb) > 1e-9;
  c.panned = differs(a.t.x, b.t.x) || differs(a.t.y, b.t.y);
  c.zoomed = differs(a.t.z, b.t.z);
  c.movedCenter = glm::length(a.center - b.center) > 1e-9;
  return c;
}

struct GestureView {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindowInteractor> iren;
  vtkNew<vtkQuatviewTrackballStyle> style;
  GestureView() {
    window->SetOffScreenRendering(1);
    window->SetSize(300, 300);
    window->AddRenderer(renderer);
    iren->SetRenderWindow(window);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(32);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    renderer->AddActor(actor);
    style->SetDefaultRenderer(renderer);
    style->SetPlaybackMode(true); // timers driven by the test
    style->SetSpinEnabled(false);
    iren->SetInteractorStyle(style);
    window->Render();
    style->ResetView();
  }
  void at(int x, int y, qv::KeyModifier m, int repeat = 0) {
    iren->SetEventInformation(x, y, m == qv::KeyModifier::Ctrl, m == qv::KeyModifier::Shift, 0,
                              repeat, nullptr);
    iren->SetAltKey(m == qv::KeyModifier::Alt);
  }
  void drag(unsigned long press, unsigned long release, qv::KeyModifier m) {
    at(200, 150, m);
    iren->InvokeEvent(press);
    for (int i = 1; i <= 5; ++i) {
      at(200 - 8 * i, 150 + 10 * i, m); // up and to the left, around the centre
      iren->InvokeEvent(vtkCommand::MouseMoveEvent);
    }
    iren->InvokeEvent(release);
  }
  void perform(const qv::GestureBinding& g) {
    switch (g.button) {
    case qv::MouseButton::Left:
      drag(vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent, g.modifier);
      break;
    case qv::MouseButton::Middle:
      drag(vtkCommand::MiddleButtonPressEvent, vtkCommand::MiddleButtonReleaseEvent, g.modifier);
      break;
    case qv::MouseButton::Right:
      drag(vtkCommand::RightButtonPressEvent, vtkCommand::RightButtonReleaseEvent, g.modifier);
      break;
    case qv::MouseButton::Wheel:
      at(220, 200, g.modifier); // off centre: a zoom to the cursor pans too
      iren->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
      break;
    case qv::MouseButton::DoubleClick:
      at(165, 160, g.modifier, 1); // on the sphere, off its centre
      iren->InvokeEvent(vtkCommand::LeftButtonPressEvent);
      iren->InvokeEvent(vtkCommand::LeftButtonReleaseEvent);
      for (int i = 0; i <= vtkQuatviewTrackballStyle::kFocusTicks; ++i) {
        style->OnTimer();
      }
      break;
    }
  }
};

// What each gesture must change, and must leave alone.
void expectGesture(qv::Gesture gesture, const Change& c, const std::string& label) {
  switch (gesture) {
  case qv::Gesture::Rotate:
    EXPECT_TRUE(c.turned && c.looksElsewhere) << label;
    EXPECT_FALSE(c.panned || c.zoomed || c.movedCenter) << label;
    break;
  case qv::Gesture::Roll:
    EXPECT_TRUE(c.turned) << label;
    EXPECT_FALSE(c.looksElsewhere || c.panned || c.zoomed || c.movedCenter) << label;
    break;
  case qv::Gesture::Pan:
    EXPECT_TRUE(c.panned) << label;
    EXPECT_FALSE(c.turned || c.zoomed || c.movedCenter) << label;
    break;
  case qv::Gesture::Zoom:
    EXPECT_TRUE(c.zoomed) << label;
    EXPECT_FALSE(c.turned || c.panned || c.movedCenter) << label;
    break;
  case qv::Gesture::ZoomToCursor:
    EXPECT_TRUE(c.zoomed && c.panned) << label;
    EXPECT_FALSE(c.turned || c.movedCenter) << label;
    break;
  case qv::Gesture::Orbit:
    EXPECT_TRUE(c.movedCenter) << label << ": L moves to the picked point";
    EXPECT_FALSE(c.turned) << label;
    break;
  }
}

} // namespace

TEST(Gestures, EveryRowOfTheTableDoesWhatItSays) {
  ASSERT_FALSE(qv::gestureBindings().empty());
  for (const qv::GestureBinding& g : qv::gestureBindings()) {
    GestureView v;
    const qv::CameraState before = v.style->GetCameraState();
    v.perform(g);
    expectGesture(g.gesture, changeBetween(before, v.style->GetCameraState()), g.label);
  }
}

// Modifiers the table does not name fall back to the button's plain row, as
// VTK's styles do; Shift wins over Ctrl on the left button.
TEST(Gestures, UnnamedModifiersFallBackToTheButtonsPlainGesture) {
  using M = qv::KeyModifier;
  GestureView v;
  const qv::CameraState before = v.style->GetCameraState();
  v.drag(vtkCommand::RightButtonPressEvent, vtkCommand::RightButtonReleaseEvent, M::Ctrl);
  expectGesture(qv::Gesture::Pan, changeBetween(before, v.style->GetCameraState()),
                "Ctrl+Right drag");
  EXPECT_EQ(qv::findGestureBinding(qv::MouseButton::Left, true, true, false)->gesture,
            qv::Gesture::Pan);
  EXPECT_EQ(qv::findGestureBinding(qv::MouseButton::Middle, false, false, true)->gesture,
            qv::Gesture::Zoom);
}

// The turntable keeps its up axis vertical: the roll row rotates there.
TEST(Gestures, TheRollRowRotatesInTurntableMode) {
  GestureView v;
  v.style->SetRotationMode(qv::RotationMode::Turntable);
  const qv::CameraState before = v.style->GetCameraState();
  v.drag(vtkCommand::LeftButtonPressEvent, vtkCommand::LeftButtonReleaseEvent,
         qv::KeyModifier::Alt);
  const Change c = changeBetween(before, v.style->GetCameraState());
  EXPECT_TRUE(c.looksElsewhere) << "a turntable drag, not a roll";
}
