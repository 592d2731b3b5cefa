// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Object mode's trackball target: the camera's gestures move one scene
// object, or the section plane, in view space by (9.5) and (9.6), composed
// with the transform it already had.
#include "TrackballTarget.h"
#include "scene/Scene.h"

#include <functional>
#include <optional>

class vtkRenderer;

namespace qv {

// One finished manipulation: the matrix before and after, of object `index`
// or (index unset) of the section plane's frame.
struct ManipulationStep {
  std::optional<std::size_t> index;
  Mat4 before{1.0};
  Mat4 after{1.0};
};

// What a manipulation moves: a matrix to read and write, and the world point
// the rotation turns about (the object's centre, the plane's origin).
struct ManipulatedPose {
  std::function<Mat4()> matrix;
  std::function<void(const Mat4&)> setMatrix;
  std::function<Vec3()> centre;
  std::optional<std::size_t> index; // the scene object, or unset for the plane
};

// The pose of scene object `index` (its world matrix, its bounds' centre).
ManipulatedPose objectPose(Scene& scene, std::size_t index);

class ObjectManipulator : public TrackballTarget {
public:
  using StepCallback = std::function<void(const ManipulationStep&)>;
  using ChangedCallback = std::function<void()>;

  ObjectManipulator(ManipulatedPose pose, vtkRenderer* renderer);

  // The scene object moved, or unset for the section plane.
  std::optional<std::size_t> index() const { return pose_.index; }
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

  ManipulatedPose pose_;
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
