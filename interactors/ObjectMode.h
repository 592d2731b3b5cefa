// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Press P over an object: it is selected and highlighted, the camera freezes,
// and the trackball's gestures move the object instead (ObjectManipulator).
// P over the section plane's outline picks the plane the same way.
// P again, Esc, or P over empty space gives the mouse back to the camera.
#include "ObjectManipulator.h"
#include "scene/Scene.h"

#include <vtkSmartPointer.h>

#include <memory>
#include <optional>

class vtkActor;
class vtkRenderer;
class vtkQuatviewTrackballStyle;

namespace qv {

class SceneRenderer;

class ObjectMode {
public:
  ObjectMode(vtkRenderer* renderer, SceneRenderer& actors, vtkQuatviewTrackballStyle* style);
  ~ObjectMode();
  ObjectMode(const ObjectMode&) = delete;
  ObjectMode& operator=(const ObjectMode&) = delete;

  void setScene(Scene* scene);
  void setStepCallback(ObjectManipulator::StepCallback cb) { onStep_ = std::move(cb); }

  // The front-most object under display point (x, y), if any.
  std::optional<std::size_t> objectAt(int x, int y) const;

  // P at (x, y): release if something is picked, else pick the section
  // plane when the cursor is on its outline, else the object under it.
  // Returns true if the mode changed.
  bool togglePick(int x, int y);
  void select(std::size_t index);
  void selectSectionPlane(); // when the plane is on
  void release();

  bool active() const { return manipulator_ != nullptr; }
  std::optional<std::size_t> selected() const; // the picked object
  bool sectionPlaneSelected() const;

  // Keeps the highlight on the object after its matrix changed.
  void refreshHighlight();

private:
  void start(ManipulatedPose pose);

  vtkRenderer* renderer_;
  SceneRenderer& actors_;
  vtkQuatviewTrackballStyle* style_;
  Scene* scene_ = nullptr;
  std::unique_ptr<ObjectManipulator> manipulator_;
  vtkSmartPointer<vtkActor> highlight_;
  ObjectManipulator::StepCallback onStep_;
};

} // namespace qv
