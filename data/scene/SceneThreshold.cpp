// SPDX-License-Identifier: BSD-3-Clause
#include "scene/SceneThreshold.h"

#include "fields/FieldStats.h"
#include "scene/MeshBuild.h"
#include "scene/SceneColoring.h"

#include <cmath>
#include <cstdio>

namespace qv {

std::string setThreshold(Scene& scene, std::size_t index, const Threshold& t) {
  if (!t.active()) {
    SceneObject& o = scene.editable(index);
    o.threshold = t;
    o.thresholdField.reset();
    scene.changed(SceneChange::Kind::Coloring, o.id);
    return {};
  }
  if (std::string problem = thresholdProblem(t); !problem.empty()) {
    return problem;
  }
  try {
    finishMeshBuild(scene, index); // the arrays are the built mesh's
  } catch (const std::exception& e) {
    return e.what();
  }
  std::string problem;
  std::shared_ptr<const FieldArray> field = resolveField(scene, index, t.array, problem);
  if (!field) {
    return problem;
  }
  // A range no value is in shows nothing: refused with the values' range, as
  // a user who typed 20..30 for materials 1-3 wants to know.
  const FieldRange r = fieldRange(*field);
  const double lo = r.valid() ? r.min : INFINITY, hi = r.valid() ? r.max : -INFINITY;
  if (!(lo <= t.max && hi >= t.min)) {
    char asked[96], values[96];
    std::snprintf(asked, sizeof asked, "%g .. %g", t.min, t.max);
    std::snprintf(values, sizeof values, "%g .. %g", lo, hi);
    return "no value of '" + t.array + "' lies in " + asked + " (its values span " +
           (lo <= hi ? std::string(values) : std::string("nothing finite")) + ")";
  }
  SceneObject& o = scene.editable(index);
  o.threshold = t;
  o.thresholdField = std::move(field);
  scene.changed(SceneChange::Kind::Coloring, o.id);
  return {};
}

} // namespace qv
