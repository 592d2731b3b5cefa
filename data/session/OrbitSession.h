// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A whole orbit in one command (`--orbit SECONDS`, Session > New Orbit): a
// closed session that turns the camera about an axis through L at constant
// speed, from a given view.
#include "session/Session.h"

#include <optional>
#include <string>

namespace qv {

enum class OrbitAxis { Up, X, Y, Z }; // Up: the start view's up vector

std::optional<OrbitAxis> orbitAxisFromName(const std::string& name); // "up", "x", "y", "z"
std::string orbitAxisName(OrbitAxis axis);

// `turns` full turns in `seconds`, starting (and, closed, ending) at `start`:
// key frames a quarter turn apart with linear interpolation (a slerp between
// two orientations a fixed world rotation apart turns about that rotation's
// axis at constant speed), the last flowing back into the first, repeating.
// The eye turns counter-clockwise about the axis seen from its tip. Throws
// std::invalid_argument for seconds <= 0 (or not finite) or turns < 1.
Session makeOrbitSession(const CameraState& start, double seconds, OrbitAxis axis = OrbitAxis::Up,
                         int turns = 1);

// An orbit that also plays a series' data time from `from` to `to` over its
// length (issue 31: `--orbit 8` on a .pvd films the run): the closing
// segment becomes a last key frame (the start, turned the whole way), so
// the session ends at `to` instead of flowing back to `from`, and every key
// frame has its share of the time. It plays once (a repeat would show the
// first time again at the end).
void playDataTime(Session& orbit, double from, double to);

} // namespace qv
