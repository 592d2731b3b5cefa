// SPDX-License-Identifier: BSD-3-Clause
#include "ObjectMode.h"

#include "QuatviewEvents.h"
#include "SceneRenderer.h"
#include "SectionPlaneOutline.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkOutlineFilter.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropPicker.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace qv {

ObjectMode::ObjectMode(vtkRenderer* renderer, SceneRenderer& actors,
                       vtkQuatviewTrackballStyle* style)
    : renderer_(renderer), actors_(actors), style_(style) {}

ObjectMode::~ObjectMode() {
  if (highlight_) {
    renderer_->RemoveActor(highlight_);
  }
}

void ObjectMode::setScene(Scene* scene) {
  if (scene != scene_) {
    release();
  }
  scene_ = scene;
}

std::optional<std::size_t> ObjectMode::objectAt(int x, int y) const {
  // A render-based pick: the front-most surface, at the cost of one frame
  // whatever the triangle count.
  auto picker = vtkSmartPointer<vtkPropPicker>::New();
  if (!picker->Pick(x, y, 0.0, renderer_)) {
    return std::nullopt;
  }
  const int index = actors_.indexOf(picker->GetViewProp());
  if (index < 0) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(index);
}

bool ObjectMode::togglePick(int x, int y) {
  if (active()) {
    release();
    return true;
  }
  // The outline first: it lies in front of what it cuts.
  if (scene_ && scene_->section().enabled && actors_.sectionOutline().near(renderer_, x, y)) {
    selectSectionPlane();
    return true;
  }
  if (const auto index = objectAt(x, y)) {
    select(*index);
    return true;
  }
  return false;
}

void ObjectMode::start(ManipulatedPose pose) {
  release();
  manipulator_ = std::make_unique<ObjectManipulator>(std::move(pose), renderer_);
  manipulator_->setStepCallback([this](const ManipulationStep& step) {
    if (onStep_) {
      onStep_(step);
    }
  });
}

void ObjectMode::selectSectionPlane() {
  if (!scene_ || !scene_->section().enabled) {
    return;
  }
  SectionPlaneOutline& outline = actors_.sectionOutline();
  ManipulatedPose pose;
  pose.matrix = [&outline] {
    return outline.frame();
  };
  pose.setMatrix = [this, &outline](const Mat4& m) {
    // The frame stays rigid under (9.5)/(9.6); its rotation is the new spin.
    outline.setSpin(glm::quat_cast(Mat3(m)));
    scene_->setSection(planeFromFrame(m, scene_->section().enabled));
  };
  pose.centre = [this] {
    return scene_->section().origin;
  };
  start(std::move(pose));
  manipulator_->setChangedCallback([this] { actors_.updateSection(*scene_); });
  outline.setPicked(true);
  style_->SetTarget(manipulator_.get());
  style_->InvokeEvent(PickModeChangedEvent);
}

void ObjectMode::select(std::size_t index) {
  if (!scene_ || index >= scene_->size()) {
    return;
  }
  start(objectPose(*scene_, index));
  manipulator_->setChangedCallback([this, index] {
    actors_.updateObject(*scene_, index);
    if (!scene_->measurements().empty()) {
      actors_.updateMeasurements(*scene_); // their ends move with the object
    }
    refreshHighlight();
  });
  // The highlight: the object's bounding box, moving with it.
  auto outline = vtkSmartPointer<vtkOutlineFilter>::New();
  outline->SetInputData(scene_->at(index).polyData);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputConnection(outline->GetOutputPort());
  highlight_ = vtkSmartPointer<vtkActor>::New();
  highlight_->SetMapper(mapper);
  highlight_->PickableOff();
  highlight_->GetProperty()->SetColor(1.0, 0.8, 0.1);
  highlight_->GetProperty()->SetLineWidth(2.0);
  highlight_->GetProperty()->LightingOff();
  renderer_->AddActor(highlight_);
  refreshHighlight();
  style_->SetTarget(manipulator_.get());
  style_->InvokeEvent(PickModeChangedEvent);
}

void ObjectMode::release() {
  if (!manipulator_) {
    return;
  }
  style_->SetTarget(nullptr); // ends a running spin, which commits its step
  manipulator_.reset();
  actors_.sectionOutline().setPicked(false);
  if (highlight_) {
    renderer_->RemoveActor(highlight_);
    highlight_ = nullptr;
  }
  style_->InvokeEvent(PickModeChangedEvent);
}

std::optional<std::size_t> ObjectMode::selected() const {
  if (!manipulator_) {
    return std::nullopt;
  }
  return manipulator_->index();
}

bool ObjectMode::sectionPlaneSelected() const {
  return manipulator_ && !manipulator_->index();
}

void ObjectMode::refreshHighlight() {
  if (!highlight_ || !manipulator_ || !manipulator_->index() || !scene_) {
    return;
  }
  if (vtkActor* actor = actors_.actor(*manipulator_->index())) {
    highlight_->SetUserMatrix(actor->GetUserMatrix());
    highlight_->SetVisibility(actor->GetVisibility());
  }
}

} // namespace qv
