// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/PlyCommonLayout.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace qv {
namespace {

// Byte offsets of the vertex record's parts (-1: absent).
struct VertexRecord {
  std::size_t size = 0;
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  int color[3] = {-1, -1, -1};
  bool normals() const { return normal[0] >= 0; }
  bool colors() const { return color[0] >= 0; }
};

bool setOnce(int& slot, std::size_t at) {
  if (slot >= 0) {
    return false; // a name twice: the general reader keeps the second as a field
  }
  slot = static_cast<int>(at);
  return true;
}

// The record's layout when every property is one the general reader gives a
// role (position, normal, colour) in the types this reader loads; the general
// reader keeps any other property as a field, so those files go to it.
std::optional<VertexRecord> vertexRecord(const PlyElement& e) {
  VertexRecord r;
  bool alpha = false;
  const char* axes[3] = {"x", "y", "z"};
  const char* normals[3] = {"nx", "ny", "nz"};
  const char* colors[3] = {"red", "green", "blue"};
  for (const PlyProperty& p : e.properties) {
    if (p.isList) {
      return std::nullopt;
    }
    bool known = false;
    for (int c = 0; c < 3 && !known; ++c) {
      if (p.name == axes[c] || p.name == normals[c]) {
        if (p.type != PlyType::Float32 ||
            !setOnce(p.name == axes[c] ? r.xyz[c] : r.normal[c], r.size)) {
          return std::nullopt;
        }
        known = true;
      } else if (p.name == colors[c]) {
        if (p.type != PlyType::UInt8 || !setOnce(r.color[c], r.size)) {
          return std::nullopt;
        }
        known = true;
      }
    }
    if (!known) {
      if (p.name != "alpha" || p.type != PlyType::UInt8 || alpha) {
        return std::nullopt;
      }
      alpha = true;
    }
    r.size += plyTypeSize(p.type);
  }
  for (int c = 0; c < 3; ++c) {
    // All of a normal's or colour's parts, or none: a part alone is a field.
    if (r.xyz[c] < 0 || (r.normal[c] < 0) != (r.normal[0] < 0) ||
        (r.color[c] < 0) != (r.color[0] < 0)) {
      return std::nullopt;
    }
  }
  if (alpha && !r.colors()) {
    return std::nullopt; // alpha without a colour is a field
  }
  return r;
}

bool isTriangleList(const PlyElement& e) {
  if (e.properties.size() != 1) {
    return false; // a face property beyond the indices is a cell field
  }
  const PlyProperty& p = e.properties[0];
  return p.isList && (p.name == "vertex_indices" || p.name == "vertex_index") &&
         p.countType == PlyType::UInt8 && (p.type == PlyType::Int32 || p.type == PlyType::UInt32);
}

// Three floats at `offsets` in a record; false when one is not finite.
bool loadFinite(const char* rec, const int offsets[3], float* out) {
  for (int c = 0; c < 3; ++c) {
    std::memcpy(out + c, rec + offsets[c], 4);
    if (!std::isfinite(out[c])) {
      return false;
    }
  }
  return true;
}

} // namespace

std::optional<MeshArrays> readCommonBinaryPly(const PlyHeader& header, std::string_view data) {
#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
  return std::nullopt; // the loads below are the host's
#endif
  // vertex then face, first in the file; later elements are never read.
  if (header.encoding != PlyEncoding::BinaryLittleEndian || header.elements.size() < 2 ||
      header.elements[0].name != "vertex" || header.elements[1].name != "face" ||
      header.find("tristrips") != nullptr || !isTriangleList(header.elements[1])) {
    return std::nullopt;
  }
  const std::optional<VertexRecord> layout = vertexRecord(header.elements[0]);
  if (!layout) {
    return std::nullopt;
  }
  const VertexRecord& r = *layout;
  const std::uint64_t nv = header.elements[0].count;
  const std::uint64_t nf = header.elements[1].count;
  constexpr std::size_t kFace = 1 + 3 * 4;
  if (nv == 0 || nv > static_cast<std::uint64_t>(std::numeric_limits<int>::max()) ||
      nv > data.size() / r.size || nf > (data.size() - nv * r.size) / kFace) {
    return std::nullopt;
  }
  MeshArrays a;
  a.points.resize(3 * nv);
  if (r.normals()) {
    a.normals.resize(3 * nv);
  }
  if (r.colors()) {
    a.colors.resize(3 * nv);
  }
  const char* rec = data.data();
  for (std::size_t v = 0; v < nv; ++v, rec += r.size) {
    if (!loadFinite(rec, r.xyz, a.points.data() + 3 * v) ||
        (r.normals() && !loadFinite(rec, r.normal, a.normals.data() + 3 * v))) {
      return std::nullopt;
    }
    if (r.colors()) {
      for (int c = 0; c < 3; ++c) {
        a.colors[3 * v + c] = static_cast<unsigned char>(rec[r.color[c]]);
      }
    }
  }
  a.faceIndices.resize(3 * nf);
  std::uint32_t* out = a.faceIndices.data();
  for (std::size_t f = 0; f < nf; ++f, rec += kFace, out += 3) {
    if (static_cast<unsigned char>(rec[0]) != 3) {
      return std::nullopt; // not a triangle: the general reader takes polygons
    }
    std::memcpy(out, rec + 1, 12);
    // Signed indices below 0 read as unsigned are above any vertex count.
    if (out[0] >= nv || out[1] >= nv || out[2] >= nv) {
      return std::nullopt;
    }
  }
  return a;
}

} // namespace qv
