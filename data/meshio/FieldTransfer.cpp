// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/FieldTransfer.h"

#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/TextScan.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>

namespace qv {

std::vector<int> duplicateOrigins(const PolyMesh& m, std::size_t fileVertices) {
  std::vector<int> origins;
  if (m.n_vertices() <= fileVertices) {
    return origins;
  }
  std::map<std::array<float, 3>, int> original;
  for (std::size_t i = 0; i < fileVertices; ++i) {
    const auto& p = m.point(PolyMesh::VertexHandle(static_cast<int>(i)));
    original.emplace(std::array<float, 3>{p[0], p[1], p[2]}, static_cast<int>(i));
  }
  for (std::size_t i = fileVertices; i < m.n_vertices(); ++i) {
    const auto& p = m.point(PolyMesh::VertexHandle(static_cast<int>(i)));
    const auto it = original.find({p[0], p[1], p[2]});
    origins.push_back(it == original.end() ? -1 : it->second);
  }
  return origins;
}

FieldList transferFields(FieldList fields, const std::vector<bool>& faceKept,
                         std::size_t fileVertices, const PolyMesh& mesh,
                         const std::vector<int>& origins, std::vector<std::string>& warnings) {
  const std::size_t kept =
      static_cast<std::size_t>(std::count(faceKept.begin(), faceKept.end(), true));
  const bool facesMatch = kept == mesh.n_faces();
  FieldList out;
  std::size_t droppedCell = 0;
  for (FieldArray& f : fields) {
    const auto comps = static_cast<std::size_t>(f.components);
    if (f.association == FieldAssociation::Point) {
      if (f.tuples() != fileVertices || f.values.size() != fileVertices * comps) {
        throw MeshFormatError("point array " + quoted(f.name) + " has " +
                              std::to_string(f.tuples()) + " values for " +
                              counted(fileVertices, "vertex", "vertices"));
      }
      // OpenMesh's copies of non-manifold vertices repeat their original's values.
      for (const int from : origins) {
        for (std::size_t c = 0; c < comps; ++c) {
          f.values.push_back(from < 0 ? std::numeric_limits<double>::quiet_NaN()
                                      : f.values[static_cast<std::size_t>(from) * comps + c]);
        }
      }
      out.push_back(std::move(f));
      continue;
    }
    if (f.tuples() != faceKept.size() || f.values.size() != faceKept.size() * comps) {
      throw MeshFormatError("cell array " + quoted(f.name) + " has " + std::to_string(f.tuples()) +
                            " values for " + counted(faceKept.size(), "face", "faces"));
    }
    if (!facesMatch) {
      ++droppedCell;
      continue;
    }
    if (kept != faceKept.size()) {
      std::size_t to = 0;
      for (std::size_t i = 0; i < faceKept.size(); ++i) {
        if (faceKept[i]) {
          std::copy_n(f.values.begin() + static_cast<std::ptrdiff_t>(i * comps), comps,
                      f.values.begin() + static_cast<std::ptrdiff_t>(to * comps));
          ++to;
        }
      }
      f.values.resize(to * comps);
    }
    out.push_back(std::move(f));
  }
  if (droppedCell > 0) {
    warnings.push_back(counted(droppedCell, "cell array was", "cell arrays were") +
                       " left out: OpenMesh kept " + std::to_string(mesh.n_faces()) + " of " +
                       counted(kept, "face", "faces") + " and their order is unknown");
  }
  return out;
}

} // namespace qv
