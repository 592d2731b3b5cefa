#pragma once
// JSON for quatview's "info" command: one object per file.
#include "meshio/MeshInfo.h"

#include <nlohmann/json_fwd.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace qv {

// Keys, in this order: file, format, format_detail, vertices, faces, edges,
// face_sizes ({"3": n, "4": m}), bounds ([xmin, xmax, ymin, ymax, zmin, zmax]
// or null), center, area, volume (null unless closed), closed, boundary_edges,
// boundary_loops, non_manifold_edges, non_manifold_vertices, non_manifold_faces,
// duplicated_vertices, isolated_vertices, dropped_faces, euler_characteristic,
// normals_from_file, colors_from_file, warnings.
nlohmann::ordered_json meshInfoToJson(const MeshInfo& info);

// Loads every file. When all load, writes a JSON array (one object per file,
// in order) to `out` and returns 0. When any cannot be loaded, writes one line
// "quatview: FILE: problem" to `err` for each such file, writes nothing to
// `out` (so it never holds a partial answer) and returns 1. No files: "[]", 0.
int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err);

} // namespace qv
