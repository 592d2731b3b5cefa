// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The scene's meshes written as they are now (--save-mesh, as MeshLab's
// server saves what it shows): each object's vertices moved by its matrix
// (its baked shear and scale are in them already), with the file's arrays
// and the computed field it is coloured by (as the file gave them: vector
// arrays are not turned with the object). .vtp and .vtu keep every array,
// .ply the scalar ones as properties; the other formats keep the geometry
// (and OFF and OM their normals and colours), and a warning names what they
// could not keep. Written atomically.
#include "scene/Scene.h"

#include <string>
#include <vector>

namespace qv {

// `target` is FILE.ext for a scene of one object, or a folder (ending in
// '/', or one that exists) that gets NAME.vtp per object. Returns the files
// written; `warnings` gets what a format could not keep. Throws
// MeshSaveError (naming the file) or std::invalid_argument (a FILE for
// several objects).
std::vector<std::string> saveSceneMeshes(Scene& scene, const std::string& target,
                                         std::vector<std::string>& warnings);

} // namespace qv
