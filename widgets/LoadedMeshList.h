// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Files as the loaders hand them to the document: drawable drafts (drawn at
// once, built behind their first frame) or meshes built already.
#include "scene/MeshBuild.h"

#include <string>
#include <vector>

namespace qv {
using LoadedMeshList = std::vector<OpenedMesh>;

inline const std::string& fileOf(const OpenedMesh& m) {
  if (m.series) {
    return m.series->listing.source; // the .pvd, not the step shown
  }
  return m.built ? m.built->file : m.draft.file;
}
} // namespace qv
