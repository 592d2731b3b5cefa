// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// --info on a time series (issue 31): its steps (file, time, counts, or why
// it is missing) and each array's range over every step, as ParaView's
// "Rescale over all timesteps" computes it.
#include "session/Session.h"

#include <nlohmann/json.hpp>

namespace qv {

// Loads every step of the series `entry` names (one at a time: the memory
// is one step's). Throws MeshLoadError when the listing cannot be read or
// no step loads.
nlohmann::ordered_json seriesInfoJson(const MeshEntry& entry);

} // namespace qv
