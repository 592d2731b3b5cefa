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

void SurfaceColoring::apply(const SceneObject& o, vtkPolyData* drawn,
                            const std::vector<std::uint32_t>& copies, vtkMapper* mapper) {
  const FieldArray* f = o.colorField.get();
  const bool point = f != nullptr && f->association == FieldAssociation::Point;
  const std::size_t expected = f == nullptr ? 0 : point ? o.mesh->n_vertices() : o.mesh->n_faces();
  active_ = o.coloring.active() && f != nullptr && f->tuples() == expected;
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
    // A point field's values for the copies of crease vertices too.
    const std::size_t tuples = expected + (point ? copies.size() : 0);
    values_->SetNumberOfTuples(static_cast<vtkIdType>(tuples));
    float* out = values_->GetPointer(0);
    nonFinite_ = false;
    for (std::size_t i = 0; i < tuples; ++i) {
      const std::size_t of = i < expected ? i : copies[i - expected];
      out[i] = static_cast<float>(fieldValue(*f, of, o.coloring.component));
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
