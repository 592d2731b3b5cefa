// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Renders a session's replay to PNG frames or an Ogg/Theora video at a fixed
// frame rate (frame i at playback time i / fps, see SessionFrames.h), through
// an OffscreenView. Deterministic: the same session gives the same bytes.
#include "scene/Scene.h"
#include "session/Session.h"

#include <functional>
#include <string>

namespace qv {

class OffscreenView;

// Called after each frame with (done, total); return false to cancel.
using ExportProgress = std::function<bool(int done, int total)>;

// Writes DIR/frame_00000.png ... (each atomically). Returns the frame count,
// or -1 if cancelled. Throws std::runtime_error naming the file on failure.
int exportPngFrames(OffscreenView& view, Scene& scene, const Session& session,
                    const std::string& dir, double fps, const ExportProgress& progress = {});

// Writes an .ogv through vtkOggTheoraWriter to a temporary file, renamed at
// the end, so a failed or cancelled export leaves no half video behind.
int exportVideo(OffscreenView& view, Scene& scene, const Session& session, const std::string& path,
                double fps, const ExportProgress& progress = {});

} // namespace qv
