// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// File > Reload and --watch (issue 31): an object read again from what is on
// disk now, keeping what the user made of it: its name, id, placement,
// look, colouring and threshold (resolved again on the new arrays), and for
// a series the scene's data time (a series listed again shows new steps).
// A shear or scale applied to the old geometry is not applied to the new
// one: the object is the file's again.
#include "scene/Scene.h"

#include <string>
#include <vector>

namespace qv {

// Reads object `index` again. Returns messages (a colouring dropped). Throws
// MeshLoadError naming the file, the object as it was.
std::vector<std::string> reloadObject(Scene& scene, std::size_t index);

// The files whose change means object `o` should be read again: its file;
// for a series its listing and step files (a numbered series also its
// folder, where new steps appear).
std::vector<std::string> watchedPaths(const SceneObject& o);

} // namespace qv
