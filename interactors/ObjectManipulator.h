#pragma once
// Object mode's trackball target: the camera's gestures move one scene
// object in view space by (9.5) and (9.6), composed with the transform the
// object already had.
#include "TrackballTarget.h"
#include "scene/Scene.h"

#include <functional>

class vtkRenderer;

namespace qv {

// One finished manipulation: the object's matrix before and after.
struct ManipulationStep {
  std::size_t index = 0;
  Mat4 before{1.0};
  Mat4 after{1.0};
};

class ObjectManipulator : public TrackballTarget {
public:
  using StepCallback = std::function<void(const ManipulationStep&)>;
  using ChangedCallback = std::function<void(std::size_t index)>;

  ObjectManipulator(Scene& scene, std::size_t index, vtkRenderer* renderer);

  std::size_t index() const { return index_; }
  // Called after every change of the matrix, and once per finished drag.
  void setChangedCallback(ChangedCallback cb) { changed_ = std::move(cb); }
  void setStepCallback(StepCallback cb) { step_ = std::move(cb); }

  void beginDrag(int x, int y) override;
  void rotate(const Quat& qInc) override;
  void pan(double dx, double dy) override;
  void zoom(double factor) override;
  void endDrag() override;

private:
  void startGesture(int x, int y, bool pickDepth);
  void apply();

  Scene& scene_;
  std::size_t index_;
  vtkRenderer* renderer_;
  Mat4 mView_{1.0};    // the view at the start of the gesture (the camera is frozen)
  Mat4 x0_{1.0};       // the object's matrix at the start of the gesture
  Vec3 cWorld_{0.0};   // its centre, with x0 applied
  Quat q_{1, 0, 0, 0}; // accumulated trackball rotation of this gesture
  Vec3 t_{0.0};        // accumulated view-space translation
  double grabDepth_ = 1.0;
  bool active_ = false;
  ChangedCallback changed_;
  StepCallback step_;
};

} // namespace qv
