// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How a session file says a mesh entry is a time series (docs/sessions.md):
//   "series": {"source": "listing", "part": "1"}   the .pvd or .series at "path"
//   "series": {"source": "numbered"}               the numbered files "path" is one of
//   "series": {"source": "files", "steps": [...]}  these files, in time order
#include "session/Session.h"

#include <nlohmann/json.hpp>
#include <string>

namespace qv {

nlohmann::ordered_json seriesToJson(const MeshEntry& entry);
// Fills entry.series, part and steps; throws JsonFieldError naming `where`.
void seriesFromJson(const nlohmann::json& j, MeshEntry& entry, const std::string& where);

} // namespace qv
