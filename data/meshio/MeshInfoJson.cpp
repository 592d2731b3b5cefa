#include "meshio/MeshInfoJson.h"

#include "meshio/MeshLoadError.h"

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
  j["warnings"] = info.warnings;
  return j;
}

int runInfoCommand(const std::vector<std::string>& files, std::ostream& out, std::ostream& err) {
  auto all = nlohmann::ordered_json::array();
  bool failed = false;
  for (const std::string& file : files) {
    try {
      all.push_back(meshInfoToJson(computeMeshInfo(loadMesh(file))));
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
  // Replacement of invalid UTF-8 in file names keeps the output valid JSON.
  out << all.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) << '\n';
  return 0;
}

} // namespace qv
