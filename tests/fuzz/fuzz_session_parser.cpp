// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: qv::sessionFromJson, and the write-back of what it accepts.
// See docs/fuzzing.md; scripts/run-fuzzers.sh builds and runs it.
#include "FuzzEntryPoints.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  qvfuzz::fuzzSessionParser(data, size); // throws (and so aborts) on a bug
  return 0;
}
