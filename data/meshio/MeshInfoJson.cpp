// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/MeshInfoJson.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace qv {

nlohmann::ordered_json meshInfoToJson(const MeshInfo& info) {
  using json = nlohmann::ordered_json;
  json j;
  j["file"] = info.file;
  if (!info.block.empty()) {
    j["block"] = info.block;
  }
  j["format"] = info.format;
  j["format_detail"] = info.formatDetail;
  j["kind"] = info.kind();
  if (info.freePoints > 0) {
    j["free_points"] = info.freePoints;
  }
  if (info.volumeCells > 0) {
    // The grid the surface is the outside of: what the section plane cuts.
    j["volume_cells"] = info.volumeCells;
    j["volume_points"] = info.volumePoints;
  }
  j["vertices"] = info.vertices;
  j["faces"] = info.faces;
  j["edges"] = info.edges;
  json sizes = json::object();
  for (const auto& [size, count] : info.faceSizes) {
    sizes[std::to_string(size)] = count;
  }
  j["face_sizes"] = sizes;
  j["bounds"] = info.bounds ? json(*info.bounds) : json(nullptr);
  j["center"] = info.center ? json(*info.center) : json(nullptr);
  j["area"] = info.area;
  j["volume"] = info.volume ? json(*info.volume) : json(nullptr);
  j["signed_volume"] = info.signedVolume ? json(*info.signedVolume) : json(nullptr);
  j["faces_inward"] = info.facesInward;
  j["closed"] = info.closed;
  j["boundary_edges"] = info.boundaryEdges;
  j["boundary_loops"] = info.boundaryLoops;
  j["non_manifold_edges"] = info.nonManifoldEdges;
  j["non_manifold_vertices"] = info.nonManifoldVertices;
  j["non_manifold_faces"] = info.nonManifoldFaces;
  j["duplicated_vertices"] = info.duplicatedVertices;
  j["isolated_vertices"] = info.isolatedVertices;
  j["dropped_faces"] = info.droppedFaces;
  j["euler_characteristic"] = info.eulerCharacteristic;
  j["normals_from_file"] = info.normalsFromFile;
  j["colors_from_file"] = info.colorsFromFile;
  json arrays = json::array();
  for (const FieldSummary& a : info.arrays) {
    json e;
    e["name"] = a.name;
    e["association"] = associationName(a.association);
    e["components"] = a.components;
    e["range"] = a.range.valid() ? json::array({a.range.min, a.range.max}) : json(nullptr);
    e["mean"] = a.range.valid() ? json(a.range.mean) : json(nullptr);
    if (a.range.nonFinite > 0) {
      e["non_finite"] = a.range.nonFinite;
    }
    if (a.computed) {
      e["computed"] = true;
    }
    if (a.scale) {
      json scale;
      scale["range"] = a.scale->valid ? json::array({a.scale->min, a.scale->max}) : json(nullptr);
      scale["kind"] = colorScaleKindName(a.scale->kind);
      scale["clipped_below"] = a.scale->clippedBelow;
      scale["clipped_above"] = a.scale->clippedAbove;
      if (!a.scale->categories.empty()) {
        scale["categories"] = a.scale->categories;
      }
      e["color_scale"] = std::move(scale);
    }
    arrays.push_back(std::move(e));
  }
  j["arrays"] = std::move(arrays);
  json memory;
  const auto perFace = [&](std::size_t bytes) {
    return info.faces > 0 ? json(std::round(10.0 * double(bytes) / double(info.faces)) / 10.0)
                          : json(nullptr);
  };
  memory["parsed_arrays_bytes"] = info.memory.parsedArrays;
  memory["drawn_surface_bytes"] = info.memory.drawnSurface;
  memory["halfedge_mesh_bytes"] = info.memory.halfedgeMesh;
  memory["bytes_per_face"] = {{"parsed_arrays", perFace(info.memory.parsedArrays)},
                              {"drawn_surface", perFace(info.memory.drawnSurface)},
                              {"halfedge_mesh", perFace(info.memory.halfedgeMesh)}};
  j["memory"] = std::move(memory);
  j["warnings"] = info.warnings;
  return j;
}

} // namespace qv
