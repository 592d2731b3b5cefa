// SPDX-License-Identifier: BSD-3-Clause
#include "GuideRepresentation.h"

#include "LineActor.h"

#include <vtkHedgeHog.h>
#include <vtkMaskPoints.h>
#include <vtkOutlineFilter.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace qv {
namespace {

// At most ~20k arrows, so a big mesh stays interactive.
vtkSmartPointer<vtkActor> normalsActor(vtkPolyData* surface) {
  constexpr vtkIdType kMaxArrows = 20000;
  auto mask = vtkSmartPointer<vtkMaskPoints>::New();
  mask->SetInputData(surface);
  mask->SetMaximumNumberOfPoints(kMaxArrows);
  mask->RandomModeOff();
  mask->SetOnRatio(std::max<vtkIdType>(1, surface->GetNumberOfPoints() / kMaxArrows));
  auto hedgehog = vtkSmartPointer<vtkHedgeHog>::New();
  hedgehog->SetInputConnection(mask->GetOutputPort());
  hedgehog->SetVectorModeToUseNormal();
  double b[6];
  surface->GetBounds(b);
  hedgehog->SetScaleFactor(0.03 * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1e-12}));
  return lineActor(hedgehog, 0.3, 0.9, 0.4);
}

vtkSmartPointer<vtkActor> boundsActor(vtkPolyData* surface) {
  auto outline = vtkSmartPointer<vtkOutlineFilter>::New();
  outline->SetInputData(surface);
  return lineActor(outline, 0.9, 0.9, 0.9);
}

} // namespace

GuideRepresentation::GuideRepresentation(vtkRenderer* renderer, Kind kind)
    : renderer_(renderer), kind_(kind) {}

GuideRepresentation::~GuideRepresentation() {
  if (actor_) {
    renderer_->RemoveActor(actor_);
  }
}

bool GuideRepresentation::wanted(const DisplayStyle& style) const {
  return kind_ == Kind::Normals ? style.showNormals : style.showBounds;
}

void GuideRepresentation::update(const DrawState& s) {
  const SceneObject& o = s.object;
  const bool want = wanted(o.display);
  if (want && !actor_ && (kind_ == Kind::Bounds || s.surface->GetPointData())) {
    actor_ = kind_ == Kind::Normals ? normalsActor(s.surface) : boundsActor(s.surface);
    actor_->GetMapper()->SetClippingPlanes(planes_);
    renderer_->AddActor(actor_);
  }
  if (actor_) {
    actor_->SetUserMatrix(s.placement);
    actor_->SetVisibility(o.visible && want);
  }
}

void GuideRepresentation::setClipping(vtkPlaneCollection* planes) {
  planes_ = planes;
  if (actor_) {
    actor_->GetMapper()->SetClippingPlanes(planes);
  }
}

} // namespace qv
