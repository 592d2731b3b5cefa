#pragma once
// JSON for quatview's "info" command: one object per file.
#include "fields/Coloring.h"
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
// normals_from_file, colors_from_file, arrays ([{name, association, components,
// range, mean[, non_finite][, computed][, color_scale]}]), warnings. The
// array a colouring names has color_scale: {range, kind ("full range",
// "1st-99th percentile", "fixed"), clipped_below, clipped_above[, categories]}.
nlohmann::ordered_json meshInfoToJson(const MeshInfo& info);

// Loads every file. When all load, writes a JSON array (one object per file,
// in order) to `out` and returns 0. When any cannot be loaded, writes one line
// "quatview: FILE: problem" to `err` for each such file, writes nothing to
// `out` (so it never holds a partial answer) and returns 1. No files: "[]", 0.
// With a colouring (--color-by) each file's arrays also list that field when
// it is a computed one ("distance": to the other files' meshes), and the
// field's entry says which colour range the colouring uses; a name that is
// neither an array nor a computed field fails like a file that cannot load.
int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err,
                   const Coloring& coloring = {});

} // namespace qv
