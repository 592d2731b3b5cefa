// SPDX-License-Identifier: BSD-3-Clause
#include "scene/SceneColoring.h"

#include "compute/ComputedFields.h"
#include "fields/Colormap.h"
#include "scene/MeshBuild.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace qv {
namespace {

// The distance from object `index` to the nearest surface among the other
// visible objects (with two meshes, MeshLab's per-vertex Hausdorff).
std::shared_ptr<const FieldArray> distanceField(const Scene& scene, std::size_t index,
                                                std::string& problem) {
  const SceneObject& from = scene.at(index);
  std::shared_ptr<FieldArray> out;
  for (std::size_t j = 0; j < scene.size(); ++j) {
    const SceneObject& to = scene.at(j);
    if (j == index || !to.visible || !to.mesh || to.mesh->n_faces() == 0) {
      continue;
    }
    FieldArray d =
        computeDistance(*from.mesh, from.matrix * from.preview, *to.mesh, to.matrix * to.preview);
    if (!out) {
      out = std::make_shared<FieldArray>(std::move(d));
      continue;
    }
    for (std::size_t i = 0; i < d.values.size(); ++i) {
      out->values[i] = std::fmin(out->values[i], d.values[i]);
    }
  }
  if (!out) {
    problem = "'distance' needs a second visible mesh with faces";
  }
  return out;
}

} // namespace

std::string availableFields(const SceneObject& o) {
  std::string s;
  for (const FieldArray& f : o.fields) {
    s += (s.empty() ? "" : ", ") + f.name;
  }
  std::string computed;
  for (const std::string& n : computedFieldNames()) {
    computed += (computed.empty() ? "" : ", ") + n;
  }
  return (s.empty() ? std::string("no arrays of its own") : "its arrays: " + s) +
         "; computed: " + computed;
}

std::shared_ptr<const FieldArray> resolveField(const Scene& scene, std::size_t index,
                                               const std::string& name, std::string& problem) {
  const SceneObject& o = scene.at(index);
  if (const FieldArray* f = findField(o.fields, name)) {
    return std::make_shared<FieldArray>(*f);
  }
  try {
    if (name == "mean-curvature") {
      return std::make_shared<FieldArray>(computeMeanCurvature(*o.mesh));
    }
    if (name == "gaussian-curvature") {
      return std::make_shared<FieldArray>(computeGaussianCurvature(*o.mesh));
    }
    if (name == "triangle-quality") {
      return std::make_shared<FieldArray>(computeTriangleQuality(*o.mesh));
    }
    if (name == "area") {
      return std::make_shared<FieldArray>(computeFaceArea(*o.mesh));
    }
    if (name == "distance") {
      return distanceField(scene, index, problem);
    }
  } catch (const std::exception& e) {
    problem = "cannot compute '" + name + "': " + e.what();
    return nullptr;
  }
  problem = "'" + o.name + "' has no array '" + name + "' (" + availableFields(o) + ")";
  return nullptr;
}

std::string setColoring(Scene& scene, std::size_t index, const Coloring& c) {
  SceneObject& o = scene.editable(index);
  if (!c.active()) {
    o.coloring = c;
    o.colorField.reset();
    scene.changed(SceneChange::Kind::Coloring, o.id);
    return {};
  }
  if (std::string problem = coloringProblem(c); !problem.empty()) {
    return problem;
  }
  // The arrays and computed fields are the built mesh's: a mesh still built
  // behind its first frame is waited for here ("distance": every mesh), so
  // no caller colours what is not there yet.
  try {
    for (std::size_t j = 0; j < scene.size(); ++j) {
      if (j == index || c.array == "distance") {
        finishMeshBuild(scene, j);
      }
    }
  } catch (const std::exception& e) {
    return e.what();
  }
  std::string problem;
  // Another map, range or scale of the field already drawn keeps it (and
  // the values on the polydata: VTK then re-maps them, uploads nothing else).
  std::shared_ptr<const FieldArray> field =
      o.colorField && o.coloring.active() && o.coloring.array == c.array
          ? o.colorField
          : resolveField(scene, index, c.array, problem);
  if (!field) {
    return problem;
  }
  if (c.component >= field->components) {
    return "array '" + c.array + "' has " + std::to_string(field->components) +
           (field->components == 1 ? " component" : " components") + "; there is no component " +
           std::to_string(c.component);
  }
  o.coloring = c;
  if (findColormap(c.colormap) != nullptr) {
    o.coloring.colormap = findColormap(c.colormap)->name; // "gray" is saved as "grey"
  }
  o.colorField = std::move(field);
  scene.changed(SceneChange::Kind::Coloring, o.id);
  return {};
}

void refreshColorField(Scene& scene, std::size_t index) {
  SceneObject& o = scene.editable(index);
  if (!o.coloring.active() || findField(o.fields, o.coloring.array) != nullptr) {
    return;
  }
  std::string problem;
  o.colorField = resolveField(scene, index, o.coloring.array, problem);
  scene.changed(SceneChange::Kind::Coloring, o.id);
}

} // namespace qv
