// SPDX-License-Identifier: BSD-3-Clause
#include "SectionPlaneOutline.h"

#include "math/Quaternion.h"
#include "math/Transforms.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace qv {
namespace {
// The square's corners and the normal stroke in the plane's frame (+z is the
// normal): corners 0-3, then the stroke from 4 (the origin) to 5.
std::array<Vec3, 6> frameShape(double size) {
  const double h = 0.5 * size;
  return {Vec3(-h, -h, 0), Vec3(h, -h, 0), Vec3(h, h, 0),
          Vec3(-h, h, 0),  Vec3(0.0),      Vec3(0, 0, 0.25 * size)};
}

double segmentDistance(double px, double py, const double* a, const double* b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  const double u =
      len2 > 0 ? std::clamp(((px - a[0]) * dx + (py - a[1]) * dy) / len2, 0.0, 1.0) : 0;
  return std::hypot(px - (a[0] + u * dx), py - (a[1] + u * dy));
}
} // namespace

SectionPlaneOutline::SectionPlaneOutline(vtkRenderer* renderer)
    : renderer_(renderer), actor_(vtkSmartPointer<vtkActor>::New()),
      points_(vtkSmartPointer<vtkPoints>::New()) {
  points_->SetNumberOfPoints(6);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType loop[5] = {0, 1, 2, 3, 0};
  lines->InsertNextCell(5, loop);
  const vtkIdType stroke[2] = {4, 5};
  lines->InsertNextCell(2, stroke);
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points_);
  poly->SetLines(lines);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  actor_->SetMapper(mapper);
  actor_->PickableOff();  // picked by near(), in screen space: lines are too thin to hit
  actor_->UseBoundsOff(); // framing and the clipping range follow the objects
  actor_->GetProperty()->LightingOff();
  actor_->GetProperty()->SetLineWidth(2.0);
  actor_->SetVisibility(0);
  setPicked(false);
  renderer_->AddActor(actor_);
}

SectionPlaneOutline::~SectionPlaneOutline() {
  renderer_->RemoveActor(actor_);
}

void SectionPlaneOutline::update(const SectionPlane& plane, double size) {
  plane_ = plane;
  size_ = size > 0.0 && std::isfinite(size) ? size : 1.0;
  if (glm::length(rotate(spin_, Vec3(0, 0, 1)) - plane.normal) > 1e-9) {
    spin_ = rotationBetween(Vec3(0, 0, 1), plane.normal);
  }
  const Mat4 f = frame();
  const auto shape = frameShape(size_);
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const Vec3 p = transformPoint(f, shape[i]);
    points_->SetPoint(static_cast<vtkIdType>(i), p.x, p.y, p.z);
  }
  points_->Modified();
  actor_->SetVisibility(plane.enabled && !hidden_ ? 1 : 0);
}

void SectionPlaneOutline::setHidden(bool hidden) {
  hidden_ = hidden;
  actor_->SetVisibility(plane_.enabled && !hidden_ ? 1 : 0);
}

void SectionPlaneOutline::setPicked(bool picked) {
  if (picked) {
    actor_->GetProperty()->SetColor(1.0, 0.8, 0.1); // object mode's highlight
  } else {
    actor_->GetProperty()->SetColor(0.35, 0.85, 0.95);
  }
}

Mat4 SectionPlaneOutline::frame() const {
  return planeFrame(plane_, spin_);
}

bool SectionPlaneOutline::visible() const {
  return actor_->GetVisibility() != 0;
}

bool SectionPlaneOutline::near(vtkRenderer* renderer, int x, int y, double pixels) const {
  if (!visible()) {
    return false;
  }
  // A corner behind the eye would project mirrored: such edges are skipped
  // (a plane seen nearly edge-on from inside its square, say).
  vtkCamera* cam = renderer->GetActiveCamera();
  const double* eye = cam->GetPosition();
  const double* dop = cam->GetDirectionOfProjection();
  double d[6][3];
  bool front[6];
  for (vtkIdType i = 0; i < 6; ++i) {
    double p[3];
    points_->GetPoint(i, p);
    front[i] = cam->GetParallelProjection() ||
               (p[0] - eye[0]) * dop[0] + (p[1] - eye[1]) * dop[1] + (p[2] - eye[2]) * dop[2] > 0.0;
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    renderer->GetDisplayPoint(d[i]);
  }
  const auto edge = [&](int a, int b) {
    return front[a] && front[b] ? segmentDistance(x, y, d[a], d[b])
                                : std::numeric_limits<double>::infinity();
  };
  double best = edge(4, 5);
  for (int i = 0; i < 4; ++i) {
    best = std::min(best, edge(i, (i + 1) % 4));
  }
  return best <= pixels;
}

} // namespace qv
