#include "RenderView.h"

#include "SceneRenderer.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>

namespace qv {

RenderView::RenderView(QWidget* parent)
    : QVTKOpenGLNativeWidget(parent), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      renderer_(vtkSmartPointer<vtkRenderer>::New()) {
  setRenderWindow(window_);
  window_->AddRenderer(renderer_);
  sceneRenderer_ = std::make_unique<SceneRenderer>(renderer_);
}

RenderView::~RenderView() = default;

vtkRenderer* RenderView::renderer() const { return renderer_; }

void RenderView::syncScene(const Scene& scene) { sceneRenderer_->sync(scene); }

void RenderView::resetCamera() { renderer_->ResetCamera(); }

void RenderView::render() { window_->Render(); }

} // namespace qv
