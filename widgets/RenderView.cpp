#include "RenderView.h"

#include "ViewController.h"

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

namespace qv {

RenderView::RenderView(QWidget* parent)
    : QVTKOpenGLNativeWidget(parent), window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()) {
  setRenderWindow(window_);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer);
  controller_ = std::make_unique<ViewController>(renderer);
  controller_->attach(window_->GetInteractor());
}

RenderView::~RenderView() = default;

vtkRenderer* RenderView::renderer() const { return controller_->renderer(); }

void RenderView::render() { window_->Render(); }

} // namespace qv
