// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// --export-paraview DIR: the session handed to ParaView (docs/scaling.md).
// Needs no display: the script is text, ParaView renders it later.
#include "AppOptions.h"

namespace qv {

// Writes DIR/render_session.py for --session (or the one SESSION.json among
// the positional arguments) and DIR/start.pvcc, the first frame's camera.
// --size and --fps override the session's hints. Returns the exit code;
// errors go to stderr as one line naming the file.
int runParaViewExport(const AppOptions& options);

} // namespace qv
