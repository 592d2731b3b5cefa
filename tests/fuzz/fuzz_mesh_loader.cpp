// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: qv::loadMesh on a scratch file whose extension the first byte picks.
// See docs/fuzzing.md; scripts/run-fuzzers.sh builds and runs it.
#include "FuzzEntryPoints.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  qvfuzz::fuzzMeshLoader(data, size); // throws (and so aborts) on a bug
  return 0;
}
