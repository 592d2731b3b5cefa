// SPDX-License-Identifier: BSD-3-Clause
#include "MeasurementActors.h"

#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace qv {
namespace {
constexpr double kColor[3] = {1.0, 0.45, 0.25};

vtkSmartPointer<vtkActor2D> overlayActor(vtkRenderer* renderer) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto world = vtkSmartPointer<vtkCoordinate>::New();
  world->SetCoordinateSystemToWorld(); // points in the world, drawn over the scene
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(poly);
  mapper->SetTransformCoordinate(world);
  auto a = vtkSmartPointer<vtkActor2D>::New();
  a->SetMapper(mapper);
  a->PickableOff(); // m and P snap to surfaces, never to a measurement's own line
  a->GetProperty()->SetColor(kColor[0], kColor[1], kColor[2]);
  a->GetProperty()->SetLineWidth(2.0);
  a->GetProperty()->SetPointSize(7.0);
  renderer->AddActor2D(a);
  return a;
}

vtkPolyData* dataOf(vtkActor2D* a) {
  return vtkPolyData::SafeDownCast(a->GetMapper()->GetInputDataObject(0, 0));
}
} // namespace

MeasurementActors::MeasurementActors(vtkRenderer* renderer)
    : renderer_(renderer), lines_(overlayActor(renderer)), dots_(overlayActor(renderer)),
      beforeRender_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  beforeRender_->SetClientData(this);
  beforeRender_->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<MeasurementActors*>(self)->layoutLabels();
  });
  renderer_->AddObserver(vtkCommand::StartEvent, beforeRender_);
}

MeasurementActors::~MeasurementActors() {
  renderer_->RemoveObserver(beforeRender_);
  clear();
  renderer_->RemoveActor2D(lines_);
  renderer_->RemoveActor2D(dots_);
}

void MeasurementActors::clear() {
  for (auto& l : labels_) {
    renderer_->RemoveActor2D(l.actor);
  }
  labels_.clear();
}

std::array<double, 4> MeasurementActors::labelBox(std::size_t i) const {
  return i < labels_.size() ? labels_[i].box : std::array<double, 4>{};
}

void MeasurementActors::layoutLabels() {
  // Places along each line, from its middle out, and a line's height above
  // or below the middle: the first that no earlier label covers.
  constexpr double kAlong[] = {0.5, 0.35, 0.65, 0.2, 0.8};
  constexpr int kAcross[] = {0, 1, -1};
  std::vector<std::array<double, 4>> taken;
  for (Label& l : labels_) {
    double box[4] = {0, 0, 0, 0};
    l.actor->GetBoundingBox(renderer_, box);
    const double w = box[1] - box[0], h = box[3] - box[2];
    std::optional<std::array<double, 4>> chosen, middle;
    for (int k = 0; k < 3 && !chosen; ++k) {
      for (const double t : kAlong) {
        const Vec3 p = l.a + t * (l.b - l.a);
        renderer_->SetWorldPoint(p.x, p.y, p.z, 1.0);
        renderer_->WorldToDisplay();
        const double* d = renderer_->GetDisplayPoint();
        const double y = d[1] + kAcross[k] * (h + 2.0);
        const std::array<double, 4> candidate = {d[0], y, d[0] + w, y + h};
        if (!middle) {
          middle = candidate; // where it goes when no place is free
        }
        const bool overlaps = std::any_of(taken.begin(), taken.end(), [&](const auto& o) {
          return candidate[0] < o[2] && candidate[2] > o[0] && candidate[1] < o[3] &&
                 candidate[3] > o[1];
        });
        if (!overlaps) {
          chosen = candidate;
          break;
        }
      }
    }
    const std::array<double, 4> at = chosen ? *chosen : *middle;
    l.actor->SetDisplayPosition(static_cast<int>(std::lround(at[0])),
                                static_cast<int>(std::lround(at[1])));
    l.box = at;
    taken.push_back(at);
  }
}

void MeasurementActors::sync(const Scene& scene, const std::optional<Vec3>& pending) {
  clear();
  auto linePoints = vtkSmartPointer<vtkPoints>::New();
  auto lineCells = vtkSmartPointer<vtkCellArray>::New();
  auto dotPoints = vtkSmartPointer<vtkPoints>::New();
  auto dotCells = vtkSmartPointer<vtkCellArray>::New();
  const auto dot = [&](const Vec3& p) {
    const vtkIdType id = dotPoints->InsertNextPoint(p.x, p.y, p.z);
    dotCells->InsertNextCell(1, &id);
  };
  for (const Measurement& m : scene.measurements()) {
    const auto a = scene.worldPoint(m.a);
    const auto b = scene.worldPoint(m.b);
    if (!a || !b) {
      continue;
    }
    const vtkIdType ids[2] = {linePoints->InsertNextPoint(a->x, a->y, a->z),
                              linePoints->InsertNextPoint(b->x, b->y, b->z)};
    lineCells->InsertNextCell(2, ids);
    dot(*a);
    dot(*b);
    char text[160];
    std::snprintf(text, sizeof text, "%s: %.4g", m.name.c_str(), glm::length(*b - *a));
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(text);
    label->PickableOff(); // placed by layoutLabels() before each frame
    vtkTextProperty* tp = label->GetTextProperty();
    tp->SetFontSize(15);
    tp->SetColor(1, 1, 1);
    tp->SetBackgroundColor(0.1, 0.1, 0.12);
    tp->SetBackgroundOpacity(0.7);
    renderer_->AddActor2D(label);
    labels_.push_back({label, *a, *b, {}});
  }
  if (pending) {
    dot(*pending);
  }
  vtkPolyData* lines = dataOf(lines_);
  lines->SetPoints(linePoints);
  lines->SetLines(lineCells);
  lines->Modified();
  vtkPolyData* dots = dataOf(dots_);
  dots->SetPoints(dotPoints);
  dots->SetVerts(dotCells);
  dots->Modified();
}

} // namespace qv
