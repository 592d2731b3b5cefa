// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What opening a file puts in the scene: one object for a mesh file, one
// per dataset of a multiblock .vtm (as ParaView's Multiblock Inspector lists
// them), one time series per part of a .pvd and one for a .series. Each block's object is opened
// from the block's own file, so a session saved with them reopens them as they were.
#include "scene/MeshBuild.h"
#include "session/Session.h"

#include <string>
#include <vector>

namespace qv {

// The objects `path` opens as, each named and with the file it is read from:
// {objectNameForFile(path), path} for a mesh file; for a .vtm, its leaves,
// named by the .vtm's name and the block path ("case/fluid/inlet") in the
// file's order, their paths resolved by resolveContainedPath. Throws
// MeshLoadError naming the .vtm and the block (a path leaving its folder, a
// missing file, another .vtm); nothing is opened yet.
std::vector<MeshEntry> objectsInFile(const std::string& path);

// The name of a series object opened from `path`: "run" for run.pvd,
// run.vtu.series and (as its first file) run_0000.vtu.
std::string seriesObjectName(const std::string& path);

// The one object `quatview --series FILES` opens: a single file's numbered
// series, or the files as steps (series/SeriesFiles.h: seriesOfFiles),
// named by what the files share ("run" for run_0000.vtu). Nothing is read.
MeshEntry seriesEntryForFiles(const std::vector<std::string>& files);

// Files opened as a window or batch opens them: every object of every file
// (objectsInFile, then openMesh). A file or block that cannot be opened is
// one line in `errors` ("FILE: problem"); the others are opened. Safe on a
// loader thread.
struct OpenedFiles {
  std::vector<OpenedMesh> meshes;
  std::vector<std::string> names; // one per mesh
  std::vector<std::string> files; // the given files that opened something (a .vtm once)
  std::vector<std::string> errors;
};
// With `asSeries` the paths are one time series (seriesEntryForFiles).
OpenedFiles openFiles(const std::vector<std::string>& paths, bool asSeries = false);

} // namespace qv
