#include "meshio/MeshInfoJson.h"

#include "meshio/MeshLoadError.h"
#include "scene/SceneColoring.h"

#include <nlohmann/json.hpp>

namespace qv {

nlohmann::ordered_json meshInfoToJson(const MeshInfo& info) {
  using json = nlohmann::ordered_json;
  json j;
  j["file"] = info.file;
  j["format"] = info.format;
  j["format_detail"] = info.formatDetail;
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
  j["warnings"] = info.warnings;
  return j;
}

int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err,
                   const Coloring& coloring) {
  const std::string& colorBy = coloring.array;
  auto all = nlohmann::ordered_json::array();
  bool failed = false;
  std::vector<MeshInfo> infos;
  Scene scene; // the meshes, in place, when a computed field is asked for
  for (const std::string& file : files) {
    try {
      LoadedMesh loaded = loadMesh(file);
      infos.push_back(computeMeshInfo(loaded));
      if (!colorBy.empty()) {
        const std::size_t i = scene.add(file, file, loaded.format, std::move(loaded.mesh));
        scene.at(i).fields = std::move(loaded.fields);
      }
    } catch (const MeshLoadError& e) {
      err << "quatview: " << e.what() << '\n';
      failed = true;
    } catch (const std::exception& e) {
      err << "quatview: " << file << ": cannot compute its statistics (" << e.what() << ")\n";
      failed = true;
    }
  }
  if (failed) {
    return 1;
  }
  for (std::size_t i = 0; i < scene.size(); ++i) {
    std::string problem;
    const auto field = resolveField(scene, i, colorBy, problem);
    if (!field) {
      err << "quatview: " << files[i] << ": " << problem << '\n';
      return 1;
    }
    const bool own = findField(scene.at(i).fields, colorBy) != nullptr;
    if (!own) {
      FieldSummary s = summarizeFields({*field}).front();
      s.computed = true;
      infos[i].arrays.push_back(std::move(s));
    }
    for (FieldSummary& s : infos[i].arrays) {
      if (s.name == colorBy) {
        s.scale = colorScale(coloring, *field); // the range the colouring draws
      }
    }
  }
  for (const MeshInfo& info : infos) {
    all.push_back(meshInfoToJson(info));
  }
  // Replacement of invalid UTF-8 in file names keeps the output valid JSON.
  out << all.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
  return 0;
}

} // namespace qv
