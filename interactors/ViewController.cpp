// SPDX-License-Identifier: BSD-3-Clause
#include "ViewController.h"

#include "InspectionTools.h"
#include "ObjectMode.h"
#include "PickLocators.h"
#include "QuatviewEvents.h"
#include "SceneRenderer.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace qv {

ViewController::ViewController(vtkRenderer* renderer)
    : renderer_(renderer), sceneRenderer_(std::make_unique<SceneRenderer>(renderer)),
      locators_(std::make_unique<PickLocators>()),
      style_(vtkSmartPointer<vtkQuatviewTrackballStyle>::New()),
      styleObserver_(vtkSmartPointer<vtkCallbackCommand>::New()),
      hoverObserver_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  style_->SetDefaultRenderer(renderer_);
  objectMode_ = std::make_unique<ObjectMode>(renderer_, *sceneRenderer_, style_);
  style_->SetPickLocators(locators_.get());
  inspection_ = std::make_unique<InspectionTools>(renderer_, *sceneRenderer_, *objectMode_, style_,
                                                  locators_.get());
  styleObserver_->SetClientData(this);
  styleObserver_->SetCallback(&ViewController::onStyleEvent);
  addCommands();
  // The probe reads what is under a cursor that moves with no button down.
  hoverObserver_->SetClientData(this);
  hoverObserver_->SetCallback([](vtkObject*, unsigned long, void* clientData, void*) {
    auto* self = static_cast<ViewController*>(clientData);
    if (self->interactor_ && self->style_->GetState() == VTKIS_NONE &&
        self->inspection_->probing()) {
      const int* pos = self->interactor_->GetEventPosition();
      self->inspection_->hover(pos[0], pos[1]);
    }
  });
  // A drag (Start*/End* of the style) draws big meshes with their proxies;
  // the style's closing render after EndInteractionEvent is full resolution.
  style_->AddObserver(vtkCommand::StartInteractionEvent, styleObserver_);
  style_->AddObserver(vtkCommand::EndInteractionEvent, styleObserver_);
}

ViewController::~ViewController() {
  style_->RemoveObserver(styleObserver_);
  for (const char* name :
       {"pick", "release", "toggle_section", "flip_section", "measure", "toggle_probe"}) {
    style_->GetCommands().remove(name); // the style may outlive this (its interactor holds it)
  }
  if (interactor_) {
    interactor_->RemoveObserver(hoverObserver_);
  }
  inspection_.reset();
  objectMode_.reset();
}

vtkRenderer* ViewController::renderer() const {
  return renderer_;
}

vtkQuatviewTrackballStyle* ViewController::style() const {
  return style_;
}

void ViewController::setStepCallback(ObjectManipulator::StepCallback cb) {
  objectMode_->setStepCallback(std::move(cb));
}

void ViewController::onStyleEvent(vtkObject*, unsigned long eventId, void* clientData, void*) {
  auto* self = static_cast<ViewController*>(clientData);
  if (eventId == vtkCommand::StartInteractionEvent || eventId == vtkCommand::EndInteractionEvent) {
    self->sceneRenderer_->setInteracting(eventId == vtkCommand::StartInteractionEvent);
  }
}

void ViewController::addCommands() {
  CommandRegistry& commands = style_->GetCommands();
  // At the cursor: where the key was pressed.
  auto cursor = [this](auto act) {
    return [this, act] {
      if (vtkRenderWindowInteractor* iren = style_->GetInteractor()) {
        const int* pos = iren->GetEventPosition();
        act(iren, pos[0], pos[1]);
      }
    };
  };
  commands.add("pick", cursor([this](vtkRenderWindowInteractor* iren, int x, int y) {
                 if (objectMode_->togglePick(x, y)) {
                   iren->Render();
                 }
               }));
  commands.add("release", [this] {
    inspection_->cancelMeasurement();
    if (objectMode_->active()) {
      objectMode_->release();
      if (vtkRenderWindowInteractor* iren = style_->GetInteractor()) {
        iren->Render();
      }
    }
  });
  commands.add("toggle_section", [this] { inspection_->toggleSection(); });
  commands.add("flip_section", [this] { inspection_->flipSection(); });
  commands.add("measure", cursor([this](vtkRenderWindowInteractor*, int x, int y) {
                 inspection_->measureAt(x, y);
               }));
  commands.add("toggle_probe", [this] {
    inspection_->setProbe(!inspection_->probing());
    if (vtkRenderWindowInteractor* iren = style_->GetInteractor()) {
      const int* pos = iren->GetEventPosition();
      inspection_->hover(pos[0], pos[1]);
    }
  });
}

void ViewController::attach(vtkRenderWindowInteractor* interactor) {
  if (interactor_) {
    interactor_->RemoveObserver(hoverObserver_);
  }
  interactor_ = interactor;
  interactor->AddObserver(vtkCommand::MouseMoveEvent, hoverObserver_);
  interactor->SetInteractorStyle(style_);
  style_->SetDefaultRenderer(renderer_);
  style_->SetCurrentRenderer(renderer_);
}

void ViewController::syncScene(Scene& scene) {
  scene_ = &scene;
  objectMode_->setScene(&scene);
  inspection_->setScene(&scene);
  if (const auto sel = objectMode_->selected(); sel && *sel >= scene.size()) {
    objectMode_->release();
  }
  sceneRenderer_->sync(scene);
  objectMode_->refreshHighlight();
  // Frame what is there when there was nothing to see before, or when the
  // camera is still where the last framing put it: a user who has not
  // navigated yet expects a newly opened mesh to be in view, not behind the
  // eye. A camera the user moved stays where it is.
  if (!scene.empty() && (!autoFramed_ || wasEmpty_ || style_->GetCameraState() == *autoFramed_)) {
    resetView();
    autoFramed_ = style_->GetCameraState();
  }
  wasEmpty_ = scene.empty();
}

void ViewController::updateObject(std::size_t index) {
  if (scene_) {
    sceneRenderer_->updateObject(*scene_, index);
    objectMode_->refreshHighlight();
  }
}

void ViewController::applyViewOptions(const ViewOptions& o, bool projectionToo) {
  viewOptions_ = o;
  style_->SetSpinEnabled(o.spin);
  if (style_->GetRotationMode() != o.rotation) {
    style_->SetRotationMode(o.rotation); // the turntable takes the view's up as its axis now
  }
  style_->SetRotationStep(o.rotationStep);
  sceneRenderer_->setLodThreshold(o.levelOfDetail ? SceneRenderer::kDefaultLodThreshold : 0);
  sceneRenderer_->setGridVisible(o.grid);
  sceneRenderer_->setBackground(o.background.bottom, o.background.top);
  sceneRenderer_->setFeatures(scene_, o.featureAngle, o.edges, o.pointSize);
  if (projectionToo && style_->GetCameraState().parallel != o.parallel) {
    style_->SetParallelProjection(o.parallel);
  }
}

bool ViewController::takeReadySplits() {
  return scene_ != nullptr && sceneRenderer_->takeReadySplits(*scene_);
}

void ViewController::resetView() {
  style_->SetCurrentRenderer(renderer_);
  style_->ResetView();
}

StateSnapshot ViewController::snapshot() const {
  StateSnapshot s;
  s.camera = style_->GetCameraState();
  vtkCamera* cam = renderer_->GetActiveCamera();
  const double* p = cam->GetPosition();
  const double* f = cam->GetFocalPoint();
  const double* u = cam->GetViewUp();
  s.frame.eye = Vec3(p[0], p[1], p[2]);
  s.frame.focal = Vec3(f[0], f[1], f[2]);
  s.frame.up = Vec3(u[0], u[1], u[2]);
  s.frame.distance = cam->GetDistance();
  s.frame.parallelScale = cam->GetParallelScale();
  const int* size = renderer_->GetSize();
  s.viewWidth = size[0];
  s.viewHeight = size[1];
  s.objectMode = objectMode_->active();
  s.sectionPicked = objectMode_->sectionPlaneSelected();
  if (const auto sel = objectMode_->selected(); sel && scene_) {
    s.selected = scene_->at(*sel).name;
  }
  return s;
}

} // namespace qv
