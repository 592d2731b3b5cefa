#pragma once
// One render view's logic, shared by the window and by batch mode: the scene's
// actors, the trackball style and the camera. The window and batch differ only
// in the render window and interactor they attach.
#include "Scene.h"
#include "StateDump.h"

#include <vtkSmartPointer.h>

#include <memory>

class vtkRenderer;
class vtkRenderWindowInteractor;
class vtkQuatviewTrackballStyle;

namespace qv {

class SceneRenderer;

class ViewController {
public:
  explicit ViewController(vtkRenderer* renderer);
  ~ViewController();
  ViewController(const ViewController&) = delete;
  ViewController& operator=(const ViewController&) = delete;

  // Makes our trackball the interactor's style, on this view's renderer.
  void attach(vtkRenderWindowInteractor* interactor);

  // Matches actors to the scene; the first time there is something to see,
  // frames it.
  void syncScene(const Scene& scene);
  void updateObject(const Scene& scene, std::size_t index);
  void resetView();

  // Camera (as the VTK camera holds it) and view size, for --dump-state.
  StateSnapshot snapshot() const;

  vtkRenderer* renderer() const;
  SceneRenderer& sceneRenderer() const { return *sceneRenderer_; }
  vtkQuatviewTrackballStyle* style() const;

private:
  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<SceneRenderer> sceneRenderer_;
  vtkSmartPointer<vtkQuatviewTrackballStyle> style_;
  bool framed_ = false;
};

} // namespace qv
