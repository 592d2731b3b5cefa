#include "MeasurementActors.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <cstdio>

namespace qv {
namespace {
constexpr double kColor[3] = {1.0, 0.45, 0.25};

vtkSmartPointer<vtkActor> overlayActor(vtkRenderer* renderer) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(poly);
  auto a = vtkSmartPointer<vtkActor>::New();
  a->SetMapper(mapper);
  a->PickableOff(); // m and P snap to surfaces, never to a measurement's own line
  a->UseBoundsOff();
  a->GetProperty()->LightingOff();
  a->GetProperty()->SetColor(kColor[0], kColor[1], kColor[2]);
  a->GetProperty()->SetLineWidth(2.0);
  a->GetProperty()->SetPointSize(7.0);
  a->GetProperty()->SetRenderPointsAsSpheres(true);
  renderer->AddActor(a);
  return a;
}

vtkPolyData* dataOf(vtkActor* a) {
  return vtkPolyData::SafeDownCast(a->GetMapper()->GetInputDataObject(0, 0));
}
} // namespace

MeasurementActors::MeasurementActors(vtkRenderer* renderer)
    : renderer_(renderer), lines_(overlayActor(renderer)), dots_(overlayActor(renderer)) {}

MeasurementActors::~MeasurementActors() {
  clear();
  renderer_->RemoveActor(lines_);
  renderer_->RemoveActor(dots_);
}

void MeasurementActors::clear() {
  for (auto& l : labels_) {
    renderer_->RemoveActor(l);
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
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    label->SetInput(text);
    const Vec3 mid = 0.5 * (*a + *b);
    label->SetPosition(mid.x, mid.y, mid.z);
    label->SetDisplayOffset(6, 6);
    label->PickableOff();
    label->UseBoundsOff();
    vtkTextProperty* tp = label->GetTextProperty();
    tp->SetFontSize(15);
    tp->SetColor(1, 1, 1);
    tp->SetBackgroundColor(0.1, 0.1, 0.12);
    tp->SetBackgroundOpacity(0.7);
    renderer_->AddActor(label);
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
