#include "ViewController.h"

#include "SceneRenderer.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCamera.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace qv {

ViewController::ViewController(vtkRenderer* renderer)
    : renderer_(renderer), sceneRenderer_(std::make_unique<SceneRenderer>(renderer)),
      style_(vtkSmartPointer<vtkQuatviewTrackballStyle>::New()) {
  style_->SetDefaultRenderer(renderer_);
}

ViewController::~ViewController() = default;

vtkRenderer* ViewController::renderer() const { return renderer_; }

vtkQuatviewTrackballStyle* ViewController::style() const { return style_; }

void ViewController::attach(vtkRenderWindowInteractor* interactor) {
  interactor->SetInteractorStyle(style_);
  style_->SetDefaultRenderer(renderer_);
  style_->SetCurrentRenderer(renderer_);
}

void ViewController::syncScene(const Scene& scene) {
  sceneRenderer_->sync(scene);
  if (!framed_ && !scene.empty()) {
    resetView();
    framed_ = true;
  }
}

void ViewController::updateObject(const Scene& scene, std::size_t index) {
  sceneRenderer_->updateObject(scene, index);
}

void ViewController::resetView() {
  style_->SetCurrentRenderer(renderer_);
  style_->ResetView();
}

} // namespace qv

namespace qv {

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
  return s;
}

} // namespace qv
