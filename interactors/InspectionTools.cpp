// SPDX-License-Identifier: BSD-3-Clause
#include "InspectionTools.h"

#include "ObjectMode.h"
#include "PickLocators.h"
#include "SceneRenderer.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCamera.h>
#include <vtkCellPicker.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace qv {
namespace {
// Up and to the right of the cursor, as a tooltip sits; flipped to the
// left or below where that would leave the view, so it is never cut off.
void placeBeside(vtkTextActor* label, vtkRenderer* renderer, int x, int y) {
  constexpr int kOffsetX = 14, kOffsetY = 10;
  double box[4] = {0, 0, 0, 0};
  label->SetPosition(0, 0);
  label->GetBoundingBox(renderer, box);
  const double w = box[1] - box[0], h = box[3] - box[2];
  const int* size = renderer->GetSize();
  double px = x + kOffsetX, py = y + kOffsetY;
  if (px + w > size[0] - 2) {
    px = x - kOffsetX - w;
  }
  if (py + h > size[1] - 2) {
    py = y - kOffsetY - h;
  }
  label->SetPosition(std::max(0.0, px), std::max(0.0, py));
}
} // namespace

InspectionTools::InspectionTools(vtkRenderer* renderer, SceneRenderer& actors,
                                 ObjectMode& objectMode, vtkQuatviewTrackballStyle* style,
                                 PickLocators* locators)
    : renderer_(renderer), actors_(actors), objectMode_(objectMode), style_(style),
      locators_(locators), label_(vtkSmartPointer<vtkTextActor>::New()),
      overlay_(vtkSmartPointer<vtkRenderer>::New()) {
  vtkTextProperty* tp = label_->GetTextProperty();
  tp->SetFontSize(13);
  tp->SetColor(1, 1, 1);
  tp->SetBackgroundColor(0.05, 0.05, 0.08);
  tp->SetBackgroundOpacity(0.75);
  tp->SetVerticalJustificationToBottom();
  label_->SetVisibility(0);
  label_->PickableOff();
  // The label is drawn by a renderer of its own over the scene's: while the
  // probe is on, the scene's renderer keeps its last picture (its backing
  // store) and puts it back when only the label moved, so a hover costs the
  // pick and the label, not a frame of the whole mesh (80 ms at 1M
  // triangles on llvmpipe).
  overlay_->SetLayer(1);
  overlay_->InteractiveOff();
  overlay_->AddActor2D(label_);
  setEdits({});
}

InspectionTools::~InspectionTools() {
  showOverlay(false);
}

void InspectionTools::setScene(Scene* scene) {
  if (scene != scene_) {
    pending_.reset();
  }
  scene_ = scene;
}

void InspectionTools::setEdits(Edits edits) {
  if (!edits.setSection) {
    edits.setSection = [this](const SectionPlane& p) {
      if (scene_) {
        scene_->setSection(p);
        actors_.updateSection(*scene_);
      }
    };
  }
  if (!edits.addMeasurement) {
    edits.addMeasurement = [this](const Measurement& m) {
      if (scene_) {
        std::vector<Measurement> list = scene_->measurements();
        list.push_back(m);
        scene_->setMeasurements(std::move(list));
        actors_.updateMeasurements(*scene_);
      }
    };
  }
  if (!edits.message) {
    edits.message = [](const std::string&) {
    };
  }
  if (!edits.probed) {
    edits.probed = [](const std::optional<ProbeReading>&) {
    };
  }
  edits_ = std::move(edits);
}

void InspectionTools::applySection(const SectionPlane& p) {
  if (!p.enabled && objectMode_.sectionPlaneSelected()) {
    objectMode_.release(); // a hidden plane cannot stay picked (a flip can)
  }
  edits_.setSection(p);
  if (scene_ && !scene_->sectionKeepsAnything()) {
    edits_.message("The section plane removes every face: C keeps the other side");
  }
  if (vtkRenderWindowInteractor* iren = style_->GetInteractor()) {
    iren->Render();
  }
}

void InspectionTools::toggleSection() {
  if (!scene_) {
    return;
  }
  if (scene_->section().enabled) {
    SectionPlane off = scene_->section();
    off.enabled = false;
    edits_.message("Section plane off");
    applySection(off);
    return;
  }
  vtkCamera* cam = renderer_->GetActiveCamera();
  const double* dop = cam->GetDirectionOfProjection();
  edits_.message("Section plane on: p over its outline moves it, C flips it, c hides it");
  applySection(planeFacingView(style_->GetCameraState().center, Vec3(dop[0], dop[1], dop[2])));
}

void InspectionTools::flipSection() {
  if (scene_ && scene_->section().enabled) {
    applySection(flipped(scene_->section()));
  }
}

void InspectionTools::measureAt(int x, int y) {
  if (!scene_) {
    return;
  }
  const auto hit = pickSurface(renderer_, x, y, actors_.pointActors(), locators_);
  const int index = hit ? actors_.indexOf(hit->prop) : -1;
  if (index < 0) {
    edits_.message("m: no surface under the cursor (a measurement's ends lie on surfaces)");
    return;
  }
  const auto i = static_cast<std::size_t>(index);
  if (i >= scene_->size() || !actors_.drawsSurface(i)) {
    edits_.message("m: the view is still moving (a spin draws a proxy); try again when it stops");
    return;
  }
  const MeasureEnd end = scene_->endAt(i, hit->point);
  if (pending_ && !scene_->worldPoint(*pending_)) {
    pending_.reset(); // its object was removed since: start over
  }
  if (!pending_) {
    pending_ = end;
    redrawPending();
    edits_.message("m: first point on " + scene_->nameOf(end.object) +
                   "; m over a second point ends it");
    return;
  }
  Measurement m;
  m.name = nextMeasurementName(scene_->measurements());
  m.a = *pending_;
  m.b = end;
  m.distance = glm::length(*scene_->worldPoint(m.b) - *scene_->worldPoint(m.a));
  pending_.reset();
  edits_.addMeasurement(m);
  redrawPending();
  const Vec3 a = *scene_->worldPoint(m.a), b = *scene_->worldPoint(m.b);
  edits_.message(measurementText(m.name, a, b));
}

void InspectionTools::cancelMeasurement() {
  if (pending_) {
    pending_.reset();
    redrawPending();
  }
}

void InspectionTools::redrawPending() {
  if (!scene_) {
    return;
  }
  actors_.setPendingMeasurement(pending_);
  actors_.updateMeasurements(*scene_);
  if (vtkRenderWindowInteractor* iren = style_->GetInteractor()) {
    iren->Render();
  }
}

vtkTextActor* InspectionTools::probeLabel() const {
  return label_;
}

void InspectionTools::showOverlay(bool on) {
  vtkRenderWindow* window = renderer_->GetRenderWindow();
  if (!window) {
    return;
  }
  renderer_->SetBackingStore(on);
  if (on && !window->HasRenderer(overlay_)) {
    window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
    window->AddRenderer(overlay_);
  } else if (!on && window->HasRenderer(overlay_)) {
    window->RemoveRenderer(overlay_);
  }
}

void InspectionTools::setProbe(bool on) {
  probe_ = on;
  showOverlay(on);
  if (on && locators_) {
    // The locators now, at the key press, not at the first hover: building
    // one takes 0.2 s at 1M triangles, 1 s at 5M.
    auto picker = vtkSmartPointer<vtkCellPicker>::New();
    locators_->prepare(picker, locators_->pickRenderer(renderer_));
  }
  if (!on) {
    label_->SetVisibility(0);
    edits_.probed(std::nullopt);
  }
  edits_.message(on ? "Probe on: hover over a surface to read it (v again turns it off)"
                    : "Probe off");
}

void InspectionTools::hover(int x, int y) {
  if (!probe_ || !scene_) {
    return;
  }
  const auto reading = probeAt(renderer_, actors_, *scene_, x, y, locators_);
  if (reading) {
    label_->SetInput(probeText(*reading, true).c_str());
    placeBeside(label_, overlay_, x, y);
  }
  label_->SetVisibility(reading ? 1 : 0);
  edits_.probed(reading);
  if (vtkRenderWindowInteractor* iren = style_->GetInteractor()) {
    iren->Render();
  }
}

} // namespace qv
