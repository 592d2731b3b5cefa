#include "meshio/CanonicalTriangles.h"

#include "mesh/TriangleMeshBuilder.h"
#include "meshio/formats/LittleEndian.h"

#include <cstdint>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

namespace qv {
namespace {

struct Parsed {
  std::vector<float> points, normals;
  std::vector<unsigned char> colors;
  std::vector<std::uint32_t> tris;
};

// PlyValidator's copy: float x y z [nx ny nz] [uchar r g b], then faces as
// "list int int vertex_indices".
bool parsePly(const MeshFileScan& scan, Parsed& out) {
  const std::string_view bytes = scan.canonical;
  const std::size_t end = bytes.find("end_header\n");
  if (end == std::string_view::npos) {
    return false;
  }
  const std::size_t nv = scan.vertices, nf = scan.faces;
  const std::size_t record = 12 + (scan.normals ? 12 : 0) + (scan.colors ? 3 : 0);
  const std::size_t data = end + 11;
  if (bytes.size() != data + record * nv + 16 * nf) {
    return false; // not all triangles (or not our layout)
  }
  out.points.resize(3 * nv);
  out.normals.resize(scan.normals ? 3 * nv : 0);
  out.colors.resize(scan.colors ? 3 * nv : 0);
  const char* p = bytes.data() + data;
  for (std::size_t i = 0; i < nv; ++i, p += record) {
    std::memcpy(&out.points[3 * i], p, 12);
    if (scan.normals) {
      std::memcpy(&out.normals[3 * i], p + 12, 12);
    }
    if (scan.colors) {
      std::memcpy(&out.colors[3 * i], p + (scan.normals ? 24 : 12), 3);
    }
  }
  out.tris.resize(3 * nf);
  for (std::size_t f = 0; f < nf; ++f, p += 16) {
    if (loadLE32(p) != 3) {
      return false;
    }
    std::memcpy(&out.tris[3 * f], p + 4, 12);
  }
  return true;
}

} // namespace

bool buildFromCanonical(MeshFileScan& scan, PolyMesh& mesh) {
  // Degenerate faces take OpenMesh's path, which drops them and says so (as
  // it re-adds non-manifold ones: buildTriangleMesh refuses those).
  if (scan.degenerateFaces > 0 || scan.nonManifoldEdges > 0 || scan.faces == 0) {
    return false;
  }
  Parsed in;
  bool parsed = false;
  if (scan.canonicalExtension == "ply") {
    parsed = parsePly(scan, in);
  } else if (scan.canonicalExtension == "stl") {
    // The validator merged the corners already; take its arrays.
    in.points = std::move(scan.stlPoints);
    in.tris = std::move(scan.stlTriangles);
    parsed = in.points.size() == 3 * scan.vertices && in.tris.size() == 3 * scan.faces;
  }
  if (!parsed || !buildTriangleMesh(in.points.data(), in.points.size() / 3, in.tris.data(),
                                    in.tris.size() / 3, mesh)) {
    mesh.clear();
    return false;
  }
  const std::size_t nv = mesh.n_vertices();
  if (nv > 0 && !in.normals.empty() && mesh.has_vertex_normals()) {
    std::memcpy(mesh.property(mesh.vertex_normals_pph()).data_vector()[0].data(), in.normals.data(),
                12 * nv);
  }
  if (nv > 0 && !in.colors.empty() && mesh.has_vertex_colors()) {
    std::memcpy(mesh.property(mesh.vertex_colors_pph()).data_vector()[0].data(), in.colors.data(),
                3 * nv);
  }
  return true;
}

} // namespace qv
