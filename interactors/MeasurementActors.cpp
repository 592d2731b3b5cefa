#include "MeasurementActors.h"

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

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
    : renderer_(renderer), lines_(overlayActor(renderer)), dots_(overlayActor(renderer)) {}

MeasurementActors::~MeasurementActors() {
  clear();
  renderer_->RemoveActor2D(lines_);
  renderer_->RemoveActor2D(dots_);
}

void MeasurementActors::clear() {
  for (auto& l : labels_) {
    renderer_->RemoveActor2D(l);
  }
  labels_.clear();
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
  for (const Measurement& m : scene.measurements) {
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
    const Vec3 mid = 0.5 * (*a + *b);
    label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    label->GetPositionCoordinate()->SetValue(mid.x, mid.y, mid.z);
    label->PickableOff();
    vtkTextProperty* tp = label->GetTextProperty();
    tp->SetFontSize(15);
    tp->SetColor(1, 1, 1);
    tp->SetBackgroundColor(0.1, 0.1, 0.12);
    tp->SetBackgroundOpacity(0.7);
    renderer_->AddActor2D(label);
    labels_.push_back(label);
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
