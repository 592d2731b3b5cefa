// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An array's range over every step of a series, as ParaView's "Rescale over
// all timesteps": what a fixed colour range must be for the colours to mean
// the same at every step (issue 31).
#include "fields/FieldStats.h"
#include "series/SeriesFiles.h"

#include <functional>
#include <string>

namespace qv {

// Loads each step that can be loaded, one at a time, and merges the finite
// values' range of `array` (its `component`, or the magnitude). Steps
// without the array are skipped. `cancelled` is asked between steps (a
// window's worker stops when the object goes). Throws MeshLoadError naming
// a step that fails to load.
FieldRange rangeOverSteps(const SeriesListing& listing, const std::string& array, int component,
                          const std::function<bool()>& cancelled = {});

} // namespace qv
