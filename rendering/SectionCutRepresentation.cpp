// SPDX-License-Identifier: BSD-3-Clause
#include "SectionCutRepresentation.h"

#include "SurfaceColoring.h"
#include "VtkMatrix.h"
#include "fields/FieldArray.h"
#include "scene/SceneLook.h"

#include <vtkActor.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkContourTriangulator.h>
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

// No boundary edge and nothing non-manifold: a cut of it has closed loops
// to fill. Asked once per mesh.
bool isClosed(const PolyMesh& mesh) {
  if (mesh.n_faces() == 0) {
    return false;
  }
  for (const auto eh : mesh.edges()) {
    if (mesh.is_boundary(eh)) {
      return false;
    }
  }
  for (const auto vh : mesh.vertices()) {
    if (!mesh.is_manifold(vh)) {
      return false;
    }
  }
  return true;
}

} // namespace

SectionCutRepresentation::SectionCutRepresentation(vtkRenderer* renderer,
                                                   const SurfaceColoring& coloring)
    : renderer_(renderer), coloring_(coloring), actor_(vtkSmartPointer<vtkActor>::New()),
      mapper_(vtkSmartPointer<vtkPolyDataMapper>::New()),
      cutter_(vtkSmartPointer<vtkCutter>::New()),
      cap_(vtkSmartPointer<vtkContourTriangulator>::New()),
      local_(vtkSmartPointer<vtkPlane>::New()), toWorld_(vtkSmartPointer<vtkMatrix4x4>::New()) {
  cutter_->SetCutFunction(local_);
  cutter_->GenerateTrianglesOn();
  actor_->SetMapper(mapper_);
  actor_->SetVisibility(false);
  actor_->SetUserMatrix(toWorld_);
  // Unlit: a cut is flat, so light adds no shape to it, only a shade that
  // changes with its angle to the light; unlit it shows the map's colour of
  // each value (and the inside colour) from any side. (Lit, a cut facing
  // away from a window's headlight was drawn in its ambient term only.)
  vtkProperty* p = actor_->GetProperty();
  p->SetAmbient(1.0);
  p->SetDiffuse(0.0);
  p->SetSpecular(0.0);
  renderer_->AddActor(actor_);
}

SectionCutRepresentation::~SectionCutRepresentation() {
  renderer_->RemoveActor(actor_);
}

bool SectionCutRepresentation::closedSurface() {
  // Asked once per mesh, and only once a plane cuts it: not on every
  // object's first frame in every view.
  const std::shared_ptr<PolyMesh> mesh = mesh_.lock(); // the scene may have replaced it
  if (mesh.get() != closedOf_) {
    closedOf_ = mesh.get();
    closed_ = mesh != nullptr && isClosed(*mesh);
  }
  return closed_;
}

vtkPolyData* SectionCutRepresentation::cut() const {
  return mapper_->GetInput();
}

void SectionCutRepresentation::update(const DrawState& s) {
  const SceneObject& o = s.object;
  volume_ = o.volume.Get();
  // The scene's surface, not the view's copy: a cap cuts closed loops, which
  // the copies of crease vertices would open.
  surface_ = o.polyData.Get();
  mesh_ = o.mesh;
  visible_ = o.visible;
  // The volume is in the file's coordinates; the drawn surface had the
  // baked matrix applied to its vertices: the cut through the volume takes
  // both, the cap of a surface only the placement.
  double baked[16];
  toVtkMatrix(volume_ != nullptr ? o.baked : Mat4(1.0), baked);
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

void SectionCutRepresentation::setDragging(bool dragging, vtkIdType lodThreshold) {
  const bool defer = dragging && volume_ == nullptr && surface_ != nullptr && lodThreshold > 0 &&
                     surface_->GetNumberOfCells() > lodThreshold;
  if (defer != deferCap_) {
    deferCap_ = defer;
    recut();
  }
}

void SectionCutRepresentation::recut() {
  if (!visible_ || plane_ == nullptr || (volume_ == nullptr && (deferCap_ || !closedSurface()))) {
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
  vtkDataSet* source = volume_ != nullptr ? volume_ : surface_;
  if (cutter_->GetInput() != source) {
    cutter_->SetInputData(source);
  }
  cutter_->Update();
  vtkPolyData* cut = cutter_->GetOutput();
  if (volume_ == nullptr) {
    // A closed surface: the cut's loops filled, in the inside colour.
    cap_->SetInputData(cut);
    cap_->Update();
    cut = cap_->GetOutput();
  }
  mapper_->SetInputData(cut);
  actor_->SetVisibility(cut->GetNumberOfCells() > 0);

  // Coloured as the surface is when the field is one of the grid's arrays.
  vtkFieldData* data = pointField_ ? static_cast<vtkFieldData*>(cut->GetPointData())
                                   : static_cast<vtkFieldData*>(cut->GetCellData());
  vtkDataArray* values_of = coloring_.active() && volume_ != nullptr
                                ? data->GetArray(coloring_of_.array.c_str())
                                : nullptr;
  vtkProperty* p = actor_->GetProperty();
  if (values_of == nullptr) {
    mapper_->ScalarVisibilityOff();
    p->SetColor(kSectionInsideColor.x, kSectionInsideColor.y, kSectionInsideColor.z);
    return;
  }
  auto values = vtkSmartPointer<vtkFloatArray>::New();
  values->SetName(SurfaceColoring::kArrayName);
  values->SetNumberOfTuples(values_of->GetNumberOfTuples());
  for (vtkIdType t = 0; t < values_of->GetNumberOfTuples(); ++t) {
    values->SetValue(t, valueOf(values_of, t, coloring_of_.component));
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
