// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One render view's logic, shared by the window (RenderView), batch mode and
// exports (OffscreenView): the scene's actors, the trackball style, object
// mode, the inspection tools and the camera. What differs is attached from
// outside: the render window and interactor, where edits go (the window's
// undo stack through InspectionTools::Edits and the step callback, batch's
// scene directly), and whether level-of-detail proxies are made in the
// background (the window's views only).
#include "ObjectManipulator.h"
#include "batch/StateDump.h"
#include "scene/Scene.h"
#include "view/ViewOptions.h"

#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <memory>
#include <optional>

class vtkCallbackCommand;
class vtkObject;
class vtkRenderer;
class vtkRenderWindowInteractor;
class vtkQuatviewTrackballStyle;

namespace qv {

class InspectionTools;
class ObjectMode;
class PickLocators;
class SceneRenderer;

class ViewController {
public:
  explicit ViewController(vtkRenderer* renderer);
  ~ViewController();
  ViewController(const ViewController&) = delete;
  ViewController& operator=(const ViewController&) = delete;

  // Makes our trackball the interactor's style, on this view's renderer.
  void attach(vtkRenderWindowInteractor* interactor);

  // Matches actors to the scene and frames it when the user has not moved
  // the camera since it was last framed. The scene must outlive the
  // controller (object mode edits it).
  void syncScene(Scene& scene);
  void updateObject(std::size_t index);
  void resetView();
  // Draws the surfaces a worker finished splitting at the feature angle
  // (SceneRenderer::takeReadySplits): true when one was (render the view).
  bool takeReadySplits();

  ObjectMode& objectMode() const { return *objectMode_; }
  // c, Shift+C, m and v: the section plane, measurements and the probe.
  InspectionTools& inspection() const { return *inspection_; }
  // Called once per finished object manipulation (an undo step).
  void setStepCallback(ObjectManipulator::StepCallback cb);

  // Camera (as the VTK camera holds it), view size, mode and selection.
  StateSnapshot snapshot() const;

  // The grid, background, rotation mode and step, spin and level of detail
  // (the axes are the window's: RenderView). The projection is set only
  // with `projectionToo` (a view's start: o changes each view's own after).
  void applyViewOptions(const ViewOptions& options, bool projectionToo = false);
  // The options as last applied (an export takes its view's).
  const ViewOptions& viewOptions() const { return viewOptions_; }

  vtkRenderer* renderer() const;
  SceneRenderer& sceneRenderer() const { return *sceneRenderer_; }
  vtkQuatviewTrackballStyle* style() const;

private:
  // The inspection and object-mode commands of the keys (CommandRegistry.h).
  void addCommands();
  static void onStyleEvent(vtkObject* caller, unsigned long eventId, void* clientData,
                           void* callData);

  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<SceneRenderer> sceneRenderer_;
  std::unique_ptr<PickLocators> locators_; // before the tools that pick with them
  vtkSmartPointer<vtkQuatviewTrackballStyle> style_;
  std::unique_ptr<ObjectMode> objectMode_;
  std::unique_ptr<InspectionTools> inspection_;
  vtkSmartPointer<vtkCallbackCommand> styleObserver_;
  vtkSmartPointer<vtkCallbackCommand> hoverObserver_;
  vtkWeakPointer<vtkRenderWindowInteractor> interactor_; // may go first
  Scene* scene_ = nullptr;
  std::optional<CameraState> autoFramed_; // the camera after the last automatic framing
  bool wasEmpty_ = true;
  ViewOptions viewOptions_;
};

} // namespace qv
