// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Standard view directions (View menu and keys), as trackball orientations.
#include "math/MathTypes.h"

#include <optional>
#include <string_view>

namespace qv {

// "PlusX" is the view from the +X side, looking down -X (ParaView's naming
// says the direction looked along; ours says where the eye sits, like f3d).
enum class ViewPreset { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ, Isometric };

// q_rot for a preset. Y is up in every view but the ones along Y, where the
// eye looks down (+Y: screen up is -Z) or up (-Y: screen up is +Z).
Quat presetOrientation(ViewPreset preset);
std::string_view presetName(ViewPreset preset); // "+x", "-x", ..., "iso"
std::optional<ViewPreset> presetFromName(std::string_view name);

} // namespace qv
