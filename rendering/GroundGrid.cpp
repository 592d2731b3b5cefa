// SPDX-License-Identifier: BSD-3-Clause
#include "GroundGrid.h"

#include "LineActor.h"

#include <vtkPlaneSource.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace qv {

GroundGrid::GroundGrid(vtkRenderer* renderer) : renderer_(renderer) {}

GroundGrid::~GroundGrid() {
  if (actor_) {
    renderer_->RemoveActor(actor_);
  }
}

void GroundGrid::setVisible(bool on) {
  visible_ = on;
  update();
}

void GroundGrid::update() {
  if (!actor_) {
    auto plane = vtkSmartPointer<vtkPlaneSource>::New();
    plane->SetResolution(20, 20);
    actor_ = lineActor(plane, 0.55, 0.57, 0.62);
    actor_->GetProperty()->SetRepresentationToWireframe();
    actor_->GetProperty()->SetOpacity(0.6);
    actor_->UseBoundsOff(); // not part of "frame all" nor of the clipping range
    renderer_->AddActor(actor_);
  }
  actor_->SetVisibility(0);
  double b[6];
  renderer_->ComputeVisiblePropBounds(b);
  if (!visible_ || !(b[0] <= b[1])) {
    return; // hidden, or nothing to stand on
  }
  // Exactly the objects' footprint: inside their bounds, so the clipping
  // range (which ignores the grid, like framing does) never cuts it.
  const double pad = 1e-6 * std::max({b[1] - b[0], b[3] - b[2], b[5] - b[4], 1.0});
  auto* plane = vtkPlaneSource::SafeDownCast(actor_->GetMapper()->GetInputAlgorithm());
  plane->SetOrigin(b[0], b[2], b[4]);
  plane->SetPoint1(std::max(b[1], b[0] + pad), b[2], b[4]);
  plane->SetPoint2(b[0], b[2], std::max(b[5], b[4] + pad));
  actor_->SetVisibility(1);
}

} // namespace qv
