#pragma once
// Press P over an object: it is selected and highlighted, the camera freezes,
// and the trackball's gestures move the object instead (ObjectManipulator).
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

  // P at (x, y): release if an object is selected, else select what is under
  // the cursor. Returns true if the mode changed.
  bool togglePick(int x, int y);
  void select(std::size_t index);
  void release();

  bool active() const { return manipulator_ != nullptr; }
  std::optional<std::size_t> selected() const;

  // Keeps the highlight on the object after its matrix changed.
  void refreshHighlight();

private:
  vtkRenderer* renderer_;
  SceneRenderer& actors_;
  vtkQuatviewTrackballStyle* style_;
  Scene* scene_ = nullptr;
  std::unique_ptr<ObjectManipulator> manipulator_;
  vtkSmartPointer<vtkActor> highlight_;
  ObjectManipulator::StepCallback onStep_;
};

} // namespace qv
