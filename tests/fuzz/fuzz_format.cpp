// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: one file format, QUATVIEW_FUZZ_EXTENSION ("vtu", ...),
// through qvfuzz::fuzzMeshFile. CMake builds one per XML dataset type
// and series listing (fuzz_vtp, fuzz_vtu, fuzz_vti, fuzz_vts, fuzz_vtr,
// fuzz_pvtu, fuzz_vtm, fuzz_pvd, fuzz_series), so
// each gets the whole fuzzing time instead of a share of fuzz_mesh_loader's.
#include "FuzzEntryPoints.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  qvfuzz::fuzzMeshFile(QUATVIEW_FUZZ_EXTENSION, data, size); // throws (and so aborts) on a bug
  return 0;
}
