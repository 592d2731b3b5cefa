// SPDX-License-Identifier: BSD-3-Clause
#include "SurfaceProbe.h"

#include "SceneRenderer.h"
#include "SurfaceColoring.h"

#include <vtkCell.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cstdio>
#include <cstring>
#include <limits>

namespace qv {
namespace {
std::string fmt(const Vec3& v) {
  char s[96];
  std::snprintf(s, sizeof s, "(%.5g, %.5g, %.5g)", v.x, v.y, v.z);
  return s;
}
// The object's fields, and a computed field it is coloured by.
std::vector<const FieldArray*> listedFields(const SceneObject& o) {
  std::vector<const FieldArray*> fields;
  for (const FieldArray& f : o.fields) {
    fields.push_back(&f);
  }
  if (o.colorField && findField(o.fields, o.colorField->name) == nullptr) {
    fields.push_back(o.colorField.get());
  }
  return fields;
}

// The named arrays of `data`, but the colouring's copy of a field (listed
// as the field itself).
std::vector<vtkDataArray*> listedArrays(vtkFieldData* data) {
  std::vector<vtkDataArray*> out;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
    vtkDataArray* array = data->GetArray(a);
    if (array && array->GetName() &&
        std::strcmp(array->GetName(), SurfaceColoring::kArrayName) != 0) {
      out.push_back(array);
    }
  }
  return out;
}

// The object's fields at vertex `v` (exact: a point has no face to
// interpolate over), and a computed field it is coloured by.
void addVertexFields(const SceneObject& o, std::size_t v, std::vector<ProbeValue>& out) {
  const std::vector<const FieldArray*> fields = listedFields(o);
  for (const FieldArray* f : fields) {
    if (f->association != FieldAssociation::Point || v >= f->tuples()) {
      continue;
    }
    ProbeValue value{f->name, true, {}};
    for (int c = 0; c < f->components; ++c) {
      value.components.push_back(f->at(v, c));
    }
    out.push_back(std::move(value));
  }
}

// A point of a point cloud: the probe snapped to it.
ProbeReading pointReading(const SceneRenderer& actors, const Scene& scene, std::size_t i,
                          const SurfaceHit& hit) {
  ProbeReading r;
  r.object = i;
  r.objectName = scene.at(i).name;
  r.world = hit.point;
  r.local = scene.endAt(i, hit.point).point;
  r.vertex = hit.vertex;
  if (vtkPolyData* poly = actors.surface(i); poly && hit.vertex < poly->GetNumberOfPoints()) {
    for (vtkDataArray* array : listedArrays(poly->GetPointData())) {
      ProbeValue v{array->GetName(), true, {}};
      for (int c = 0; c < array->GetNumberOfComponents(); ++c) {
        v.components.push_back(array->GetComponent(hit.vertex, c));
      }
      r.values.push_back(std::move(v));
    }
  }
  addVertexFields(scene.at(i), static_cast<std::size_t>(hit.vertex), r.values);
  return r;
}

} // namespace

std::optional<ProbeReading> probeAt(vtkRenderer* renderer, const SceneRenderer& actors,
                                    const Scene& scene, int x, int y, PickLocators* locators) {
  const auto hit = pickSurface(renderer, x, y, actors.pointActors(), locators);
  if (!hit) {
    return std::nullopt;
  }
  const int index = actors.indexOf(hit->prop);
  if (index < 0 || static_cast<std::size_t>(index) >= scene.size()) {
    return std::nullopt;
  }
  const auto i = static_cast<std::size_t>(index);
  if (hit->vertex >= 0) {
    return pointReading(actors, scene, i, *hit);
  }
  // The view's copy of the surface: the scene's points and cells.
  vtkPolyData* poly = actors.surface(i);
  if (!poly || !actors.drawsSurface(i) || hit->cell >= poly->GetNumberOfCells()) {
    return std::nullopt; // a proxy is drawn (a spin): its cells are not the mesh's
  }
  ProbeReading r;
  r.object = i;
  r.objectName = scene.at(i).name;
  r.world = hit->point;
  r.local = scene.endAt(i, hit->point).point;
  // The mesh's face (a threshold draws some of them); a volume's
  // thresholded surface is not the mesh's: its own cell, its own arrays.
  const vtkIdType face = actors.sourceFace(i, hit->cell);
  r.face = face >= 0 ? face : hit->cell;

  vtkCell* cell = poly->GetCell(hit->cell);
  const vtkIdType n = cell->GetNumberOfPoints();
  std::vector<double> weights(static_cast<std::size_t>(std::max<vtkIdType>(n, 1)));
  double x3[3] = {r.local.x, r.local.y, r.local.z}, closest[3], pcoords[3], dist2 = 0;
  int subId = 0;
  cell->EvaluatePosition(x3, closest, subId, pcoords, dist2, weights.data());
  double best = std::numeric_limits<double>::infinity();
  for (vtkIdType k = 0; k < n; ++k) {
    double p[3];
    poly->GetPoint(cell->GetPointId(k), p);
    const double d = glm::length(Vec3(p[0], p[1], p[2]) - r.local);
    if (d < best) {
      best = d;
      const vtkIdType v = actors.sourcePoint(i, cell->GetPointId(k)); // a crease's copy: its vertex
      r.vertex = v >= 0 ? v : cell->GetPointId(k);
    }
  }
  for (vtkDataArray* array : listedArrays(poly->GetPointData())) {
    ProbeValue v{
        array->GetName(), true,
        std::vector<double>(static_cast<std::size_t>(array->GetNumberOfComponents()), 0.0)};
    for (vtkIdType k = 0; k < n; ++k) {
      for (std::size_t c = 0; c < v.components.size(); ++c) {
        v.components[c] += weights[static_cast<std::size_t>(k)] *
                           array->GetComponent(cell->GetPointId(k), static_cast<int>(c));
      }
    }
    r.values.push_back(std::move(v));
  }
  for (vtkDataArray* array : listedArrays(poly->GetCellData())) {
    ProbeValue v{array->GetName(), false, {}};
    for (int c = 0; c < array->GetNumberOfComponents(); ++c) {
      v.components.push_back(array->GetComponent(hit->cell, c));
    }
    r.values.push_back(std::move(v));
  }
  // The object's fields (the polydata's points and cells are its vertices
  // and faces, in order), and a computed field it is coloured by.
  const SceneObject& o = scene.at(i);
  const std::vector<const FieldArray*> fields =
      face >= 0 ? listedFields(o) : std::vector<const FieldArray*>{};
  for (const FieldArray* f : fields) {
    const bool point = f->association == FieldAssociation::Point;
    const std::size_t comps = static_cast<std::size_t>(f->components);
    ProbeValue v{f->name, point, std::vector<double>(comps, 0.0)};
    if (point) {
      for (vtkIdType k = 0; k < n; ++k) {
        const auto id = static_cast<std::size_t>(actors.sourcePoint(i, cell->GetPointId(k)));
        for (std::size_t c = 0; c < comps && id < f->tuples(); ++c) {
          v.components[c] += weights[static_cast<std::size_t>(k)] * f->at(id, static_cast<int>(c));
        }
      }
    } else if (static_cast<std::size_t>(face) < f->tuples()) {
      for (std::size_t c = 0; c < comps; ++c) {
        v.components[c] = f->at(static_cast<std::size_t>(face), static_cast<int>(c));
      }
    }
    r.values.push_back(std::move(v));
  }
  return r;
}

std::string probeText(const ProbeReading& r, bool multiline) {
  const char* sep = multiline ? "\n" : "  ";
  // A point of a cloud has no face: "point N".
  std::string s =
      r.objectName + sep +
      (r.face < 0 ? "point " + std::to_string(r.vertex)
                  : "face " + std::to_string(r.face) + ", vertex " + std::to_string(r.vertex)) +
      sep + "at " + fmt(r.world);
  if (r.local != r.world) {
    s += std::string(sep) + "object " + fmt(r.local);
  }
  for (const ProbeValue& v : r.values) {
    s += std::string(sep) + v.name + (v.perPoint ? "" : " (face)") + " ";
    if (v.components.size() == 1) {
      char one[32];
      std::snprintf(one, sizeof one, "%.5g", v.components[0]);
      s += one;
      continue;
    }
    s += "(";
    for (std::size_t c = 0; c < v.components.size(); ++c) {
      char one[32];
      std::snprintf(one, sizeof one, "%s%.4g", c ? ", " : "", v.components[c]);
      s += one;
    }
    s += ")";
  }
  return s;
}

} // namespace qv
