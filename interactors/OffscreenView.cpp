// SPDX-License-Identifier: BSD-3-Clause
#include "OffscreenView.h"

#include "ViewController.h"

#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

namespace qv {

OffscreenView::OffscreenView(int width, int height)
    : window_(vtkSmartPointer<vtkRenderWindow>::New()),
      interactor_(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New()) {
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(0); // deterministic frames, and what llvmpipe draws fastest
  window_->SetSize(width, height);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer);
  interactor_->SetRenderWindow(window_);
  interactor_->SetSize(width, height);
  controller_ = std::make_unique<ViewController>(renderer);
  controller_->attach(interactor_);
  window_->Render(); // sizes are known from here on
}

OffscreenView::~OffscreenView() = default;

vtkRenderWindow* OffscreenView::window() const {
  return window_;
}

vtkGenericRenderWindowInteractor* OffscreenView::interactor() const {
  return interactor_;
}

void OffscreenView::render() {
  window_->Render();
}

} // namespace qv
