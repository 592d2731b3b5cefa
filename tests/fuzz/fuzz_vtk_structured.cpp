// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: legacy .vtk structured datasets (STRUCTURED_POINTS,
// STRUCTURED_GRID, RECTILINEAR_GRID) through qvfuzz::fuzzLegacyStructured.
#include "FuzzEntryPoints.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  qvfuzz::fuzzLegacyStructured(data, size); // throws (and so aborts) on a bug
  return 0;
}
