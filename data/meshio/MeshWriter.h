// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Saves meshes through OpenMesh's writers, atomically: the mesh is written to
// a temporary file next to the target (".NAME.tmp-XXXXXX.EXT", keeping the
// extension OpenMesh picks its writer by), flushed, and renamed over the
// target. On any failure the temporary file is removed, the old file survives
// and MeshSaveError names the file.
#include "fields/FieldArray.h"
#include "mesh/Mesh.h"

#include <string>
#include <vector>

namespace qv {

struct SaveOptions {
  bool binary = true;  // PLY and STL (OM is always binary; OBJ and OFF never)
  bool normals = true; // vertex normals, when the mesh has them (not STL)
  bool colors = true;  // vertex colours, when the mesh has them (PLY, OFF, OM)
};

// The format follows the extension: obj, off, ply, stl, om, vtp or vtu.
// Polygons are triangulated for STL only (a copy; the mesh is not changed).
// Fields (one tuple per vertex or face of this mesh) are written to .vtp and
// .vtu (all, zlib-compressed) and .ply (the scalar ones, as properties:
// PlyWriter.h).
// The names of the fields a format does not keep (a .obj keeps none; a
// .ply no vector array), for a warning.
std::vector<std::string> fieldsNotKept(const std::string& extension, const FieldList& fields);

void saveMesh(const PolyMesh& mesh, const std::string& path);
void saveMesh(const PolyMesh& mesh, const std::string& path, const SaveOptions& options);
void saveMesh(const PolyMesh& mesh, const std::string& path, const SaveOptions& options,
              const FieldList& fields);

} // namespace qv
