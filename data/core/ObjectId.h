// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Which scene object a key frame, a measurement end, a colouring or an undo
// step means. The scene gives each object an id when it is added and never
// changes or reuses it; names are for people and may change. 0 is no object.
// Here, below every other data/ folder, because sessions and measurements
// (plain values, no scene) refer to objects too.
#include <cstdint>

namespace qv {

using ObjectId = std::uint64_t;
inline constexpr ObjectId kNoObject = 0;

} // namespace qv
