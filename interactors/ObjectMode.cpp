#include "ObjectMode.h"

#include "QuatviewEvents.h"
#include "SceneRenderer.h"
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
  if (const auto index = objectAt(x, y)) {
    select(*index);
    return true;
  }
  return false;
}

void ObjectMode::select(std::size_t index) {
  if (!scene_ || index >= scene_->size()) {
    return;
  }
  release();
  manipulator_ = std::make_unique<ObjectManipulator>(*scene_, index, renderer_);
  manipulator_->setChangedCallback([this](std::size_t i) {
    actors_.updateObject(*scene_, i);
    refreshHighlight();
  });
  manipulator_->setStepCallback([this](const ManipulationStep& step) {
    if (onStep_) {
      onStep_(step);
    }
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

void ObjectMode::refreshHighlight() {
  if (!highlight_ || !manipulator_ || !scene_) {
    return;
  }
  if (vtkActor* actor = actors_.actor(manipulator_->index())) {
    highlight_->SetUserMatrix(actor->GetUserMatrix());
    highlight_->SetVisibility(actor->GetVisibility());
  }
}

} // namespace qv
