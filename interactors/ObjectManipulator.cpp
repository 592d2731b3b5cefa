// SPDX-License-Identifier: BSD-3-Clause
#include "ObjectManipulator.h"

#include "math/ObjectMath.h"
#include "math/Quaternion.h"
#include "math/TrackballMath.h"
#include "math/Transforms.h"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkPropPicker.h>
#include <vtkRenderer.h>

namespace qv {
namespace {
Mat4 viewMatrixOf(vtkCamera* camera) {
  vtkMatrix4x4* m = camera->GetViewTransformMatrix();
  std::array<double, 16> rows{};
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      rows[static_cast<std::size_t>(4 * r + c)] = m->GetElement(r, c);
    }
  }
  return fromRowMajor(rows);
}
} // namespace

ManipulatedPose objectPose(Scene& scene, std::size_t index) {
  // By id: the object stays the one picked whatever else is opened or
  // removed meanwhile; gone, it is left alone.
  const ObjectId id = scene.at(index).id;
  ManipulatedPose pose;
  pose.matrix = [&scene, id] {
    const auto i = scene.indexOf(id);
    return i ? scene.at(*i).matrix : Mat4(1.0);
  };
  pose.setMatrix = [&scene, id](const Mat4& m) {
    scene.setMatrix(id, m);
  };
  pose.centre = [&scene, id] {
    const auto i = scene.indexOf(id);
    return i ? scene.objectBounds(*i).center() : Vec3(0.0);
  };
  pose.index = index;
  return pose;
}

ObjectManipulator::ObjectManipulator(ManipulatedPose pose, vtkRenderer* renderer)
    : pose_(std::move(pose)), renderer_(renderer) {}

void ObjectManipulator::startGesture(int x, int y, bool pickDepth) {
  mView_ = viewMatrixOf(renderer_->GetActiveCamera());
  x0_ = pose_.matrix();
  cWorld_ = pose_.centre();
  q_ = quatIdentity();
  t_ = Vec3(0.0);
  // Pan speed follows the grabbed point's depth, so it stays under the cursor;
  // off the object, the centre's depth.
  grabDepth_ = -transformPoint(mView_, cWorld_).z;
  if (pickDepth) {
    auto picker = vtkSmartPointer<vtkPropPicker>::New();
    if (picker->Pick(x, y, 0.0, renderer_)) {
      const double* p = picker->GetPickPosition();
      grabDepth_ = -transformPoint(mView_, Vec3(p[0], p[1], p[2])).z;
    }
  }
  active_ = true;
}

void ObjectManipulator::beginDrag(int x, int y) {
  endDrag(); // a spin still running after the last release ends here
  startGesture(x, y, true);
}

void ObjectManipulator::rotate(const Quat& qInc) {
  if (!active_) {
    startGesture(0, 0, false);
  }
  // The same accumulation as the camera's q_rot := q_rot q_inc; (9.6) turns
  // the object by its conjugate, so the surface follows the cursor.
  q_ = applyIncrement(q_, qInc);
  apply();
}

void ObjectManipulator::pan(double dx, double dy) {
  if (!active_) {
    startGesture(0, 0, false);
  }
  vtkCamera* cam = renderer_->GetActiveCamera();
  const int* size = renderer_->GetSize();
  t_ += viewPanOffset(dx, dy, grabDepth_, cam->GetViewAngle(), size[1],
                      cam->GetParallelProjection() != 0, cam->GetParallelScale());
  apply();
}

void ObjectManipulator::zoom(double factor) {
  if (!active_) {
    startGesture(0, 0, false);
  }
  const Vec3 cView = transformPoint(mView_, cWorld_);
  // Never closer than a thousandth of where the gesture started.
  t_ = viewZoomOffset(cView, t_, factor, 1e-3 * glm::length(cView));
  apply();
}

void ObjectManipulator::apply() {
  pose_.setMatrix(manipulatedMatrix(x0_, mView_, q_, t_, cWorld_));
  if (changed_) {
    changed_();
  }
}

void ObjectManipulator::endDrag() {
  if (!active_) {
    return;
  }
  active_ = false;
  const Mat4 now = pose_.matrix();
  if (maxAbsDifference(now, x0_) > 0.0 && step_) {
    step_({pose_.index, x0_, now});
  }
}

} // namespace qv
