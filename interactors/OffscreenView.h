// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A render view without a window: an offscreen render window, a generic
// interactor (no event loop), and the same ViewController the window uses.
// Batch mode and exports render through this.
#include <vtkSmartPointer.h>

#include <memory>

class vtkGenericRenderWindowInteractor;
class vtkRenderWindow;

namespace qv {

class Scene;
class ViewController;

class OffscreenView {
public:
  OffscreenView(int width, int height);
  ~OffscreenView();
  OffscreenView(const OffscreenView&) = delete;
  OffscreenView& operator=(const OffscreenView&) = delete;

  ViewController& controller() const { return *controller_; }
  vtkRenderWindow* window() const;
  vtkGenericRenderWindowInteractor* interactor() const;
  void render();

private:
  vtkSmartPointer<vtkRenderWindow> window_;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> interactor_;
  std::unique_ptr<ViewController> controller_;
};

} // namespace qv
