// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An object's colouring made real: the field its name means (the file's
// array of that name, else a computed field), checked against the
// colouring's settings and kept on the object for the renderer.
#include "fields/Coloring.h"
#include "scene/Scene.h"

#include <memory>
#include <string>

namespace qv {

// The field `name` means on object `index`: its own array first (a file's
// "area" wins over the computed one), else a computed field ("distance" to
// the other visible objects). Null with `problem` set when there is none;
// the problem lists what there is.
std::shared_ptr<const FieldArray> resolveField(const Scene& scene, std::size_t index,
                                               const std::string& name, std::string& problem);

// Sets object `index`'s colouring (an inactive one: the solid colour).
// Returns "" or what is wrong (unknown array, component out of range, bad
// settings), leaving the object as it was.
std::string setColoring(Scene& scene, std::size_t index, const Coloring& coloring);

// After the geometry or the placement changed: computed fields are made
// again (curvature after a bake, distance after a move); file arrays stay.
void refreshColorField(Scene& scene, std::size_t index);

// "quality, intensity (computed: mean-curvature, ...)": for messages.
std::string availableFields(const SceneObject& object);

} // namespace qv
