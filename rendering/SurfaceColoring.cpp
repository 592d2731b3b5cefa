// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceColoring.h"

#include "fields/Colormap.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkFloatArray.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <limits>

namespace qv {

vtkSmartPointer<vtkColorTransferFunction> makeTransferFunction(const Coloring& c,
                                                               const ColorScale& s) {
  auto lut = vtkSmartPointer<vtkColorTransferFunction>::New();
  lut->SetColorSpaceToRGB(); // the control points are RGB, interpolated linearly
  lut->SetNanColor(kNanColor.r, kNanColor.g, kNanColor.b);
  lut->ClampingOn();
  const ColormapTable* map = findColormap(c.colormap);
  if (map == nullptr) {
    map = findColormap(kDefaultColormap);
  }
  lut->SetScale(s.log ? VTK_CTF_LOG10 : VTK_CTF_LINEAR);
  const double lo = s.log ? std::log10(s.min) : s.min;
  const double hi = s.log ? std::log10(s.max) : s.max;
  for (std::size_t i = 0; i < map->count; ++i) {
    const ColormapPoint& p = map->points[i];
    const double x = lo + p.x * (hi - lo);
    lut->AddRGBPoint(s.log ? std::pow(10.0, x) : x, p.r, p.g, p.b);
  }
  return lut;
}

namespace {

// A VTK array's value as fieldValue() takes a field's: a component, or the
// magnitude.
double ownValue(vtkDataArray* a, std::size_t tuple, int component) {
  const auto t = static_cast<vtkIdType>(tuple);
  const int n = a->GetNumberOfComponents();
  if (component >= 0 && component < n) {
    return a->GetComponent(t, component);
  }
  if (n == 1) {
    return a->GetComponent(t, 0);
  }
  double sum = 0.0;
  for (int c = 0; c < n; ++c) {
    sum += a->GetComponent(t, c) * a->GetComponent(t, c);
  }
  return std::sqrt(sum);
}

} // namespace

SurfaceColoring::SurfaceColoring() = default;

SurfaceColoring::~SurfaceColoring() {
  removeValues();
}

vtkColorTransferFunction* SurfaceColoring::transferFunction() const {
  return lut_;
}

vtkSmartPointer<vtkPolyData> SurfaceColoring::proxySource(vtkPolyData* full) const {
  auto source = vtkSmartPointer<vtkPolyData>::New();
  source->SetPoints(full->GetPoints());
  source->SetPolys(full->GetPolys());
  if (!active_ || !values_) {
    return source;
  }
  vtkSmartPointer<vtkFloatArray> cells = values_;
  if (field_->association == FieldAssociation::Point) {
    cells = vtkSmartPointer<vtkFloatArray>::New();
    cells->SetName(kArrayName);
    cells->SetNumberOfTuples(full->GetNumberOfPolys());
    vtkCellArray* polys = full->GetPolys();
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    vtkIdType c = 0;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids); ++c) {
      double sum = 0.0;
      for (vtkIdType k = 0; k < n; ++k) {
        sum += values_->GetValue(ids[k]);
      }
      cells->SetValue(c, static_cast<float>(n > 0 ? sum / static_cast<double>(n) : 0.0));
    }
  }
  source->GetCellData()->AddArray(cells);
  return source;
}

void SurfaceColoring::applyToProxy(vtkMapper* proxyMapper) const {
  if (!active_) {
    proxyMapper->ScalarVisibilityOff(); // the proxy has no colours of its own
    return;
  }
  proxyMapper->SetLookupTable(lut_);
  proxyMapper->UseLookupTableScalarRangeOn();
  proxyMapper->SetColorModeToMapScalars();
  proxyMapper->SetScalarModeToUseCellFieldData();
  proxyMapper->SelectColorArray(kArrayName);
  proxyMapper->ScalarVisibilityOn();
}

void SurfaceColoring::removeValues() {
  if (on_) {
    on_->GetPointData()->RemoveArray(kArrayName);
    on_->GetCellData()->RemoveArray(kArrayName);
  }
  on_ = nullptr;
  field_ = nullptr;
  values_ = nullptr;
}

void SurfaceColoring::forget() {
  on_ = nullptr;
  field_ = nullptr;
  values_ = nullptr;
}

void SurfaceColoring::apply(const SceneObject& o, vtkPolyData* drawn, const SurfaceIds& ids,
                            vtkMapper* mapper) {
  const FieldArray* f = o.colorField.get();
  const bool point = f != nullptr && f->association == FieldAssociation::Point;
  const std::size_t expected = f == nullptr ? 0 : point ? o.mesh->n_vertices() : o.mesh->n_faces();
  // A copy of other ids: its own array of the field's name (a volume's
  // arrays reach its thresholded surface through VTK's filters).
  vtkDataArray* own =
      f == nullptr || ids.meshIds
          ? nullptr
          : (point ? static_cast<vtkFieldData*>(drawn->GetPointData()) : drawn->GetCellData())
                ->GetArray(f->name.c_str());
  active_ = o.coloring.active() && f != nullptr &&
            (ids.meshIds ? f->tuples() == expected : own != nullptr);
  if (!active_) {
    removeValues();
    mapper->SetScalarModeToDefault();
    mapper->SetColorModeToDefault(); // a file's RGB colours are drawn as they are
    mapper->SetScalarVisibility(o.colorsFromFile);
    mapper->InterpolateScalarsBeforeMappingOff();
    return;
  }
  if (f == field_.get() && on_.Get() == drawn && o.coloring == applied_ &&
      mapper->GetLookupTable() == lut_.Get()) {
    return; // as drawn: a move of the object changes none of this
  }
  applied_ = o.coloring;
  if (f != field_.get() || o.coloring.component != component_ || on_.Get() != drawn) {
    removeValues();
    values_ = vtkSmartPointer<vtkFloatArray>::New();
    values_->SetName(kArrayName);
    // A point field's values for the copies of crease vertices too; a face
    // field's for the faces drawn.
    const std::size_t tuples = own != nullptr ? static_cast<std::size_t>(own->GetNumberOfTuples())
                               : point        ? expected + ids.copies.size()
                               : ids.faces.empty() ? expected
                                                   : ids.faces.size();
    values_->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    float* out = values_->GetPointer(0);
    nonFinite_ = false;
    for (std::size_t i = 0; i < tuples; ++i) {
      if (own != nullptr) {
        out[i] = static_cast<float>(ownValue(own, i, o.coloring.component));
      } else {
        const std::size_t of = point ? (i < expected ? i : ids.copies[i - expected])
                                     : (ids.faces.empty() ? i : ids.faces[i]);
        out[i] = static_cast<float>(fieldValue(*f, of, o.coloring.component));
      }
      nonFinite_ = nonFinite_ || !std::isfinite(out[i]);
    }
    (point ? static_cast<vtkFieldData*>(drawn->GetPointData()) : drawn->GetCellData())
        ->AddArray(values_);
    on_ = drawn;
    field_ = o.colorField;
    component_ = o.coloring.component;
  }
  scale_ = colorScale(o.coloring, *f);
  ColorScale mapped = scale_;
  if (!mapped.valid) { // no value to map (all NaN): any scale draws them in the NaN colour
    mapped = ColorScale{};
    mapped.valid = true;
  }
  lut_ = makeTransferFunction(o.coloring, mapped);
  mapper->SetLookupTable(lut_);
  mapper->UseLookupTableScalarRangeOn();
  mapper->SetColorModeToMapScalars();
  mapper->SetScalarMode(point ? VTK_SCALAR_MODE_USE_POINT_FIELD_DATA
                              : VTK_SCALAR_MODE_USE_CELL_FIELD_DATA);
  mapper->SelectColorArray(kArrayName);
  mapper->ScalarVisibilityOn();
  mapper->SetInterpolateScalarsBeforeMapping(point);
}

} // namespace qv
