// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// --batch: the same scene, view controller, trackball and event player as the
// window, on an offscreen render window.
#include "AppOptions.h"

namespace qv {

// Returns the process exit code; errors go to stderr as one line.
int runBatch(const AppOptions& options);

} // namespace qv
