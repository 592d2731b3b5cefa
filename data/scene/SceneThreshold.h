// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An object's threshold made real (fields/Threshold.h): the field its name
// means (a file array, else a computed field, as colourings resolve them),
// checked and kept on the object for the views, which draw only the kept
// cells (a volume: the outer surface of its kept cells).
#include "fields/Threshold.h"
#include "scene/Scene.h"

#include <string>

namespace qv {

// Sets object `index`'s threshold (an inactive one: every cell). Returns ""
// or what is wrong (an unknown array, a bad range, a range no cell is in),
// leaving the object as it was.
std::string setThreshold(Scene& scene, std::size_t index, const Threshold& threshold);

} // namespace qv
