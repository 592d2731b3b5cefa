// SPDX-License-Identifier: BSD-3-Clause
#include "SectionCutRepresentation.h"

#include "SurfaceColoring.h"
#include "VtkMatrix.h"
#include "fields/FieldArray.h"
#include "scene/SceneLook.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkCutter.h>
#include <vtkDataSet.h>
#include <vtkFloatArray.h>
#include <vtkMatrix4x4.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <cmath>

namespace qv {
namespace {

// The number of tuple `t` the colouring maps: one component, or the length.
float valueOf(vtkDataArray* a, vtkIdType t, int component) {
  const int n = a->GetNumberOfComponents();
  if (component >= 0 && component < n) {
    return static_cast<float>(a->GetComponent(t, component));
  }
  if (n == 1) {
    return static_cast<float>(a->GetComponent(t, 0));
  }
  double sum = 0;
  for (int c = 0; c < n; ++c) {
    const double v = a->GetComponent(t, c);
    sum += v * v;
  }
  return static_cast<float>(std::sqrt(sum));
}

} // namespace

SectionCutRepresentation::SectionCutRepresentation(vtkRenderer* renderer,
                                                   const SurfaceColoring& coloring)
    : renderer_(renderer), coloring_(coloring), actor_(vtkSmartPointer<vtkActor>::New()),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      cutter_(vtkSmartPointer<vtkCutter>::New()), local_(vtkSmartPointer<vtkPlane>::New()),
      toWorld_(vtkSmartPointer<vtkMatrix4x4>::New()) {
  cutter_->SetCutFunction(local_);
  cutter_->GenerateTrianglesOn();
  actor_->SetMapper(mapper_);
  actor_->SetVisibility(false);
  actor_->SetUserMatrix(toWorld_);
  vtkProperty* p = actor_->GetProperty();
  p->SetAmbient(0.15);
  p->SetDiffuse(0.85);
  p->SetSpecular(0.0);
  renderer_->AddActor(actor_);
}

SectionCutRepresentation::~SectionCutRepresentation() {
  renderer_->RemoveActor(actor_);
}

vtkPolyData* SectionCutRepresentation::cut() const {
  return mapper_->GetInput();
}

void SectionCutRepresentation::update(const DrawState& s) {
  const SceneObject& o = s.object;
  volume_ = o.volume.Get();
  visible_ = o.visible && volume_ != nullptr;
  // The volume is in the file's coordinates; the drawn surface had the
  // baked matrix applied to its vertices: the cut takes both.
  double baked[16];
  toVtkMatrix(o.baked, baked);
  auto b = vtkSmartPointer<vtkMatrix4x4>::New();
  b->DeepCopy(baked);
  vtkMatrix4x4::Multiply4x4(s.placement, b, toWorld_);
  toWorld_->Modified(); // the actor redraws by the matrix's time
  coloring_of_ = o.coloring;
  pointField_ = o.colorField == nullptr || o.colorField->association == FieldAssociation::Point;
  recut();
}

void SectionCutRepresentation::setClipping(vtkPlaneCollection* planes) {
  plane_ = planes != nullptr && planes->GetNumberOfItems() > 0 ? planes->GetItem(0) : nullptr;
  recut();
}

void SectionCutRepresentation::recut() {
  if (!visible_ || plane_ == nullptr) {
    actor_->SetVisibility(false);
    return;
  }
  // The plane in the volume's coordinates: a point maps by the inverse,
  // a normal by the transpose of the matrix (9.1: for any invertible
  // matrix, not only the orthonormal ones the reference inverts).
  auto inverse = vtkSmartPointer<vtkMatrix4x4>::New();
  vtkMatrix4x4::Invert(toWorld_, inverse);
  double origin[4] = {0, 0, 0, 1}, normal[3], local[4];
  plane_->GetOrigin(origin);
  plane_->GetNormal(normal);
  inverse->MultiplyPoint(origin, local);
  double n[3];
  for (int i = 0; i < 3; ++i) {
    n[i] = toWorld_->GetElement(0, i) * normal[0] + toWorld_->GetElement(1, i) * normal[1] +
           toWorld_->GetElement(2, i) * normal[2];
  }
  local_->SetOrigin(local[0] / local[3], local[1] / local[3], local[2] / local[3]);
  local_->SetNormal(n);
  if (cutter_->GetInput() != volume_) {
    cutter_->SetInputData(volume_);
  }
  cutter_->Update();
  vtkPolyData* cut = cutter_->GetOutput();
  mapper_->SetInputData(cut);
  actor_->SetVisibility(cut->GetNumberOfCells() > 0);

  // Coloured as the surface is when the field is one of the grid's arrays.
  vtkFieldData* data = pointField_ ? static_cast<vtkFieldData*>(cut->GetPointData())
                                   : static_cast<vtkFieldData*>(cut->GetCellData());
  vtkDataArray* source = coloring_.active() ? data->GetArray(coloring_of_.array.c_str()) : nullptr;
  vtkProperty* p = actor_->GetProperty();
  if (source == nullptr) {
    mapper_->ScalarVisibilityOff();
    p->SetColor(kSectionInsideColor.x, kSectionInsideColor.y, kSectionInsideColor.z);
    return;
  }
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName(SurfaceColoring::kArrayName);
  values->SetNumberOfTuples(source->GetNumberOfTuples());
  for (vtkIdType t = 0; t < source->GetNumberOfTuples(); ++t) {
    values->SetValue(t, valueOf(source, t, coloring_of_.component));
  }
  data->AddArray(values);
  mapper_->SetLookupTable(coloring_.transferFunction());
  mapper_->UseLookupTableScalarRangeOn();
  mapper_->SetColorModeToMapScalars();
  mapper_->SetScalarMode(pointField_ ? VTK_SCALAR_MODE_USE_POINT_FIELD_DATA
                                     : VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
  mapper_->SelectColorArray(SurfaceColoring::kArrayName);
  mapper_->SetInterpolateScalarsBeforeMapping(pointField_);
  mapper_->ScalarVisibilityOn();
}

} // namespace qv
