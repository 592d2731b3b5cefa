// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The view's inspection keys (issue 18), shared by the window and batch:
// c shows or hides the section plane (through L, facing the camera), Shift+C
// flips it, m places a measurement's ends on surfaces, v turns the probe on
// and off (while on, hovering reads the surface under the cursor). Scene
// edits go through Edits, so the window can make them undoable; batch applies
// them at once (the defaults).
#include "SurfaceProbe.h"
#include "inspect/Measurement.h"
#include "inspect/SectionPlane.h"

#include <vtkSmartPointer.h>

#include <functional>
#include <optional>
#include <string>

class vtkRenderer;
class vtkTextActor;
class vtkQuatviewTrackballStyle;

namespace qv {

class ObjectMode;
class PickLocators;
class SceneRenderer;
class Scene;

class InspectionTools {
public:
  struct Edits {
    std::function<void(const SectionPlane&)> setSection;
    std::function<void(const Measurement&)> addMeasurement;
    std::function<void(const std::string&)> message; // the status bar, or stderr
    std::function<void(const std::optional<ProbeReading>&)> probed;
  };

  // `locators`: the view's, for every pick (not owned).
  InspectionTools(vtkRenderer* renderer, SceneRenderer& actors, ObjectMode& objectMode,
                  vtkQuatviewTrackballStyle* style, PickLocators* locators);
  ~InspectionTools();
  InspectionTools(const InspectionTools&) = delete;
  InspectionTools& operator=(const InspectionTools&) = delete;

  void setScene(Scene* scene);
  // Replaces the default edits (which change the scene directly); an unset
  // function keeps its default.
  void setEdits(Edits edits);

  void toggleSection();
  void flipSection();
  void measureAt(int x, int y);
  void cancelMeasurement();
  bool measuring() const { return pending_.has_value(); }

  void setProbe(bool on);
  bool probing() const { return probe_; }
  // A mouse move at (x, y) with no button down: reads the surface there.
  void hover(int x, int y);
  // The label by the cursor (where it is placed, for tests).
  vtkTextActor* probeLabel() const;

private:
  // The label's renderer in the window, and the scene's backing store, while
  // the probe is on.
  void showOverlay(bool on);
  void applySection(const SectionPlane& p);
  void redrawPending();

  vtkRenderer* renderer_;
  SceneRenderer& actors_;
  ObjectMode& objectMode_;
  vtkQuatviewTrackballStyle* style_;
  PickLocators* locators_;
  Scene* scene_ = nullptr;
  Edits edits_;
  std::optional<MeasureEnd> pending_;
  bool probe_ = false;
  vtkSmartPointer<vtkTextActor> label_;
  vtkSmartPointer<vtkRenderer> overlay_; // the label's layer over the scene
};

} // namespace qv
