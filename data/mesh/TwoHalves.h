// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Two halves of one loop at once, for the mesh's own passes (flat normals, the
// bridge's connectivity): fixed halves, so a result never depends on the core
// count. The callers' halves must not throw (they are plain array loops).
#include <system_error>
#include <thread>

namespace qv {

template <class Lower, class Upper> void runBothHalves(Lower&& lower, Upper&& upper) {
  if (std::thread::hardware_concurrency() >= 2) {
    try {
      std::thread other(upper);
      lower();
      other.join();
      return;
    } catch (const std::system_error&) {
      // No thread to spare (it never started): both halves run here.
    }
  }
  lower();
  upper();
}

} // namespace qv
