// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/CanonicalCopy.h"

#include "meshio/formats/LittleEndian.h"

#include <cstring>
#include <utility>

namespace qv {
namespace {

void appendFloat(std::string& out, float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  appendLE32(out, bits);
}

std::string canonicalPly(const MeshArrays& a) {
  const std::size_t nv = a.vertexCount(), nf = a.faceCount();
  const bool normals = !a.normals.empty(), colors = !a.colors.empty();
  std::string out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
  if (normals) {
    out += "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (colors) {
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  // OpenMesh finds the data 12 bytes after the token before end_header, so
  // the header must end in exactly "<token>\nend_header\n".
  out +=
      "element face " + std::to_string(nf) + "\nproperty list int int vertex_indices\nend_header\n";
  out.reserve(out.size() + nv * 27 + 4 * (nf + a.faceIndices.size()));
  for (std::size_t i = 0; i < nv; ++i) {
    for (std::size_t c = 0; c < 3; ++c) {
      appendFloat(out, a.points[3 * i + c]);
    }
    if (normals) {
      for (std::size_t c = 0; c < 3; ++c) {
        appendFloat(out, a.normals[3 * i + c]);
      }
    }
    if (colors) {
      for (std::size_t c = 0; c < 3; ++c) {
        out += static_cast<char>(a.colors[3 * i + c]);
      }
    }
  }
  for (std::size_t f = 0; f < nf; ++f) {
    const std::size_t n = a.faceSize(f);
    const std::uint32_t* corners = a.face(f);
    appendLE32(out, static_cast<std::uint32_t>(n));
    for (std::size_t j = 0; j < n; ++j) {
      appendLE32(out, corners[j]);
    }
  }
  return out;
}

std::string canonicalStl(const MeshArrays& a) {
  const std::size_t nf = a.faceCount();
  std::string out(80, ' ');
  out.replace(0, 18, "quatview canonical");
  appendLE32(out, static_cast<std::uint32_t>(nf));
  out.reserve(84 + 50 * nf);
  for (std::size_t f = 0; f < nf; ++f) {
    out.append(12, '\0'); // OpenMesh ignores the facet normal; normals are computed
    const std::uint32_t* corners = a.face(f);
    for (std::size_t c = 0; c < 3; ++c) {
      for (std::size_t k = 0; k < 3; ++k) {
        appendFloat(out, a.points[3 * std::size_t{corners[c]} + k]);
      }
    }
    out.append(2, '\0');
  }
  return out;
}

} // namespace

std::string takeCanonicalCopy(MeshFileScan& scan) {
  if (scan.canonicalExtension == "ply") {
    return canonicalPly(scan.arrays);
  }
  if (scan.canonicalExtension == "stl") {
    return canonicalStl(scan.arrays);
  }
  return std::exchange(scan.canonical, std::string());
}

} // namespace qv
