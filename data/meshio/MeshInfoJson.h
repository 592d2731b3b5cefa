// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// JSON for quatview's "info" command: one object per file.
#include "meshio/MeshInfo.h"

#include <nlohmann/json_fwd.hpp>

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

} // namespace qv
