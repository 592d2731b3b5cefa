// SPDX-License-Identifier: BSD-3-Clause
#pragma once

namespace qv {

// Makes glibc's malloc keep one arena for every thread; call first in main(),
// before any thread starts. Why: opening a file spreads its work over threads
// (the read beside the GL context, the halfedge build beside the first frame,
// llvmpipe's rasterizers), and with an arena per thread each thread's freed
// blocks went back to the kernel and came back as fresh pages: 1M triangles
// of STL took 81,000 page faults to its first frame, 44,000 with one arena,
// and 1.7 s instead of 1.2 s (measured with perf stat under Xvfb). With two
// cores the lock one arena takes is not contended. QUATVIEW_MALLOC_ARENAS=0
// keeps glibc's default (the benchmark compares both).
void useOneMallocArena();

} // namespace qv
