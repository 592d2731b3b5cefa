// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/OmParser.h"

#include "meshio/formats/LittleEndian.h"

#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace qv {
namespace {

// OMFormat::Chunk values (OpenMesh/Core/IO/OMFormat.hh).
enum Entity { kVertex = 0, kMesh = 1, kFace = 2, kEdge = 4, kHalfedge = 6, kSentinel = 7 };
enum Type {
  kPos = 0,
  kNormal = 1,
  kTexcoord = 2,
  kStatus = 3,
  kColor = 4,
  kCustom = 6,
  kTopology = 7
};
constexpr std::uint8_t kMaxVersion = (2 << 5) | 2; // 2.2, what OpenMesh 9.0 writes and reads

struct ChunkHeader {
  bool named;
  unsigned entity, type, dim, bits;
};

const char* entityName(unsigned e) {
  switch (e) {
  case kVertex:
    return "vertex";
  case kFace:
    return "face";
  case kEdge:
    return "edge";
  case kHalfedge:
    return "halfedge";
  case kMesh:
    return "mesh";
  default:
    return "entity";
  }
}

std::string typeName(unsigned t) {
  switch (t) {
  case kPos:
    return "position";
  case kNormal:
    return "normal";
  case kTexcoord:
    return "texcoord";
  case kStatus:
    return "status";
  case kColor:
    return "color";
  case kCustom:
    return "custom";
  case kTopology:
    return "topology";
  default:
    return "type " + std::to_string(t);
  }
}

class Cursor {
public:
  Cursor(std::string_view bytes, std::size_t pos) : b_(bytes), pos_(pos) {}
  std::size_t left() const { return b_.size() - pos_; }
  std::size_t pos() const { return pos_; }
  std::uint64_t unsignedLE(std::size_t n) {
    const std::uint64_t v = loadLE(b_.data() + pos_, n);
    pos_ += n;
    return v;
  }
  // As OMFormat's restore into an int: signed at the stored width, truncated.
  long long signedLE(std::size_t n) {
    const std::uint64_t u = unsignedLE(n);
    switch (n) {
    case 1:
      return static_cast<std::int8_t>(u);
    case 2:
      return static_cast<std::int16_t>(u);
    case 4:
      return static_cast<std::int32_t>(u);
    default:
      return static_cast<int>(static_cast<std::int64_t>(u));
    }
  }
  void skip(std::size_t n) { pos_ += n; }

private:
  std::string_view b_;
  std::size_t pos_;
};

// Step 1: the 16-byte header, its counts checked against the file's size.
struct OmHeader {
  char meshType = 'T';
  std::uint8_t version = 0;
  bool halfedgeFormat = false; // 2.0 and later
  std::uint64_t nv = 0, nf = 0, ne = 0, nh = 0;
};

OmHeader readOmHeader(std::string_view bytes, Cursor& in) {
  if (bytes.size() < 16) {
    throw MeshFormatError("is too short for an OpenMesh .om file (" + std::to_string(bytes.size()) +
                          " bytes; the header alone is 16)");
  }
  if (bytes[0] != 'O' || bytes[1] != 'M') {
    throw MeshFormatError("does not start with the OpenMesh 'OM' signature");
  }
  OmHeader h;
  h.meshType = bytes[2];
  if (h.meshType != 'T' && h.meshType != 'Q' && h.meshType != 'P') {
    throw MeshFormatError("has an unknown OM mesh type " + std::to_string(int(h.meshType)));
  }
  h.version = static_cast<std::uint8_t>(bytes[3]);
  if (h.version > kMaxVersion) {
    throw MeshFormatError("uses .om version " + std::to_string(h.version >> 5) + "." +
                          std::to_string(h.version & 0x1f) + "; this OpenMesh reads up to 2.2");
  }
  h.halfedgeFormat = (h.version >> 5) >= 2;
  h.nv = in.unsignedLE(4);
  h.nf = in.unsignedLE(4);
  h.ne = in.unsignedLE(4);
  const std::uint64_t room = bytes.size() - 16;
  // Least bytes per element: 3 floats per vertex, one index per face, six per edge.
  if (h.nv > room / 12) {
    throw MeshFormatError("header declares " + std::to_string(h.nv) +
                          " vertices but the file has room for at most " +
                          std::to_string(room / 12));
  }
  if (h.nf > room) {
    throw MeshFormatError("header declares " + std::to_string(h.nf) +
                          " faces but the file has room for at most " + std::to_string(room));
  }
  if (h.halfedgeFormat && h.ne > room / 6) {
    throw MeshFormatError("header declares " + std::to_string(h.ne) +
                          " edges but the file has room for at most " + std::to_string(room / 6));
  }
  if (h.nv == 0) {
    throw MeshFormatError("contains no vertices (the header declares 0)");
  }
  h.nh = 2 * h.ne;
  return h;
}

// Step 2: the chunks, one method per kind, each checking what OpenMesh
// would otherwise trust (indices in range, dimensions it asserts on, order).
class ChunkReader {
public:
  ChunkReader(const OmHeader& header, Cursor& in, MeshFileScan& scan)
      : h_(header), in_(in), scan_(scan) {}

  void readAll() {
    for (std::size_t chunk = 0; in_.left() >= 2; ++chunk) {
      const std::uint64_t raw = in_.unsignedLE(2);
      c_ = ChunkHeader{((raw >> 1) & 1) != 0, unsigned((raw >> 2) & 7), unsigned((raw >> 5) & 15),
                       unsigned((raw >> 11) & 7), unsigned((raw >> 14) & 3)};
      if (c_.entity == kSentinel) {
        break;
      }
      what_ = "OM chunk " + std::to_string(chunk) + " (" + entityName(c_.entity) + " " +
              typeName(c_.type) + ")";
      readChunk();
    }
    if (!havePos_) {
      throw MeshFormatError("has no vertex position chunk");
    }
    if (h_.halfedgeFormat && h_.nf > 0 && (!haveFaceTopo_ || !haveHalfedgeTopo_)) {
      throw MeshFormatError("declares faces but has no face or halfedge topology chunk");
    }
  }

private:
  void readChunk() {
    if (c_.named) {
      skipString();
    }
    count_ = c_.entity == kVertex ? h_.nv
             : c_.entity == kFace ? h_.nf
             : c_.entity == kEdge ? h_.ne
             : c_.entity == kMesh ? 1
                                  : h_.nh;
    intSize_ = std::size_t(1) << c_.bits;
    realSize_ = c_.bits == 0 ? 4 : c_.bits == 1 ? 8 : 0;
    const bool vertexOrFace = c_.entity == kVertex || c_.entity == kFace;
    if (c_.type == kCustom) {
      customProperty();
    } else if (c_.entity == kVertex && c_.type == kPos) {
      positions();
    } else if (vertexOrFace && c_.type == kNormal) {
      c_.entity == kVertex ? needPositions() : needFaces();
      if (realSize_ == 0) {
        throw MeshFormatError(what_ + " stores normals in an unsupported layout");
      }
      requireDimensions(3, "normals");
      scan_.normals = scan_.normals || c_.entity == kVertex;
      vectors(3 * realSize_);
    } else if (vertexOrFace && c_.type == kColor) {
      c_.entity == kVertex ? needPositions() : needFaces();
      requireDimensions(3, "colours");
      scan_.colors = scan_.colors || c_.entity == kVertex;
      vectors(3);
    } else if (c_.type == kStatus && c_.entity != kMesh) {
      needOwner();
      requireDimensions(1, "status flags");
      vectors(4);
    } else if (c_.type == kTexcoord && (c_.entity == kVertex || c_.entity == kHalfedge)) {
      if (c_.entity == kVertex) {
        needPositions();
      }
      requireDimensions(2, "texture coordinates");
      vectors(8);
    } else if (c_.type == kTopology && c_.entity == kVertex) {
      vertexTopology();
    } else if (c_.type == kTopology && c_.entity == kHalfedge) {
      halfedgeTopology();
    } else if (c_.type == kTopology && c_.entity == kFace) {
      faceTopology();
    } else {
      throw MeshFormatError(what_ + " is a chunk this reader cannot skip safely");
    }
  }

  void need(std::uint64_t n) const {
    if (n > in_.left()) {
      throw MeshFormatError(what_ + " runs past the end of the file (needs " + std::to_string(n) +
                            " bytes, " + std::to_string(in_.left()) + " left)");
    }
  }
  void needPositions() const {
    if (!havePos_) {
      throw MeshFormatError(what_ + " comes before the vertex positions");
    }
  }
  void needFaces() const {
    if (!haveFaceTopo_ && h_.nf > 0) {
      throw MeshFormatError(what_ + " comes before the face topology");
    }
  }
  // Vertex and face properties come after what they belong to.
  void needOwner() const {
    if (c_.entity == kVertex) {
      needPositions();
    } else if (c_.entity == kFace) {
      needFaces();
    }
  }
  void skipString() {
    need(1);
    const std::size_t len = in_.unsignedLE(1);
    need(len);
    in_.skip(len);
  }
  // OpenMesh asserts each standard property's dimension (a failed assert
  // aborts the process): refuse any other here.
  void requireDimensions(unsigned dims, const char* kind) const {
    if (c_.dim + 1 != dims) {
      throw MeshFormatError(what_ + " stores " + kind + " with " + std::to_string(c_.dim + 1) +
                            " components; OpenMesh reads only " + std::to_string(dims));
    }
  }
  void vectors(std::size_t elementBytes) {
    if (count_ > 0 && elementBytes > in_.left() / count_) {
      need(count_ * elementBytes); // throws with the sizes
    }
    in_.skip(count_ * elementBytes);
  }

  void customProperty() {
    if (c_.entity != kVertex && c_.entity != kFace && c_.entity != kEdge &&
        c_.entity != kHalfedge && c_.entity != kMesh) {
      throw MeshFormatError(what_ + " has an unknown entity " + std::to_string(c_.entity));
    }
    needOwner();
    if (h_.version > ((2 << 5) | 1)) { // 2.2 stores the property's type name
      skipString();
    }
    need(4);
    const std::size_t block = in_.unsignedLE(4);
    need(block);
    in_.skip(block);
  }

  void positions() {
    if (havePos_) {
      throw MeshFormatError(what_ + " repeats the vertex positions");
    }
    if (realSize_ == 0 || c_.dim != 2) {
      throw MeshFormatError(what_ + " stores positions in an unsupported layout");
    }
    need(count_ * 3 * realSize_);
    for (std::uint64_t v = 0; v < count_; ++v) {
      for (int c = 0; c < 3; ++c) {
        const std::uint64_t bits = in_.unsignedLE(realSize_);
        double d = 0.0;
        if (realSize_ == 4) {
          float f = 0.0f;
          const auto b32 = static_cast<std::uint32_t>(bits);
          std::memcpy(&f, &b32, 4);
          d = f;
        } else {
          std::memcpy(&d, &bits, 8);
        }
        if (!std::isfinite(d) || std::fabs(d) > std::numeric_limits<float>::max()) {
          throw MeshFormatError("vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                (std::isnan(d) ? "nan" : "inf") + ")");
        }
      }
    }
    havePos_ = true;
  }

  void vertexTopology() {
    needPositions();
    if (haveVertexTopo_) {
      throw MeshFormatError(what_ + " repeats the vertex topology");
    }
    need(count_ * intSize_);
    for (std::uint64_t v = 0; v < count_; ++v) {
      const long long he = in_.signedLE(intSize_);
      if (he < -1 || (he >= 0 && static_cast<std::uint64_t>(he) >= h_.nh)) {
        throw MeshFormatError("vertex " + std::to_string(v) + " refers to halfedge " +
                              std::to_string(he) + " but there are " + std::to_string(h_.nh) +
                              " halfedges");
      }
    }
    haveVertexTopo_ = true;
  }

  void halfedgeTopology() {
    if (haveHalfedgeTopo_) {
      throw MeshFormatError(what_ + " repeats the halfedge topology");
    }
    need(h_.ne * 6 * intSize_);
    for (std::uint64_t i = 0; i < h_.nh; ++i) {
      const long long next = in_.signedLE(intSize_);
      const long long to = in_.signedLE(intSize_);
      const long long face = in_.signedLE(intSize_);
      const std::string he = "halfedge " + std::to_string(i);
      if (next < 0 || static_cast<std::uint64_t>(next) >= h_.nh) {
        throw MeshFormatError(he + " has next halfedge " + std::to_string(next) +
                              " but there are " + std::to_string(h_.nh) + " halfedges");
      }
      if (to < 0 || static_cast<std::uint64_t>(to) >= h_.nv) {
        throw MeshFormatError(he + " points to vertex " + std::to_string(to) + " but there are " +
                              std::to_string(h_.nv) + " vertices");
      }
      if (face < -1 || (face >= 0 && static_cast<std::uint64_t>(face) >= h_.nf)) {
        throw MeshFormatError(he + " belongs to face " + std::to_string(face) + " but there are " +
                              std::to_string(h_.nf) + " faces");
      }
    }
    haveHalfedgeTopo_ = true;
  }

  void faceTopology() {
    needPositions();
    if (haveFaceTopo_) {
      throw MeshFormatError(what_ + " repeats the face topology");
    }
    for (std::uint64_t f = 0; f < h_.nf; ++f) {
      if (!h_.halfedgeFormat) {
        // Before 2.0: vertex index lists ('P' meshes store each length).
        std::uint64_t n = h_.meshType == 'T' ? 3 : 4;
        if (h_.meshType == 'P') {
          need(2);
          n = in_.unsignedLE(2);
        }
        need(n * intSize_);
        for (std::uint64_t j = 0; j < n; ++j) {
          const std::uint64_t v = in_.unsignedLE(intSize_);
          if (v >= h_.nv) {
            throw MeshFormatError("face " + std::to_string(f) + " refers to vertex " +
                                  std::to_string(v) + " but there are " + std::to_string(h_.nv) +
                                  " vertices");
          }
        }
        continue;
      }
      need(intSize_);
      const long long he = in_.signedLE(intSize_);
      if (he < 0 || static_cast<std::uint64_t>(he) >= h_.nh) {
        throw MeshFormatError("face " + std::to_string(f) + " refers to halfedge " +
                              std::to_string(he) + " but there are " + std::to_string(h_.nh) +
                              " halfedges");
      }
    }
    haveFaceTopo_ = true;
  }

  const OmHeader& h_;
  Cursor& in_;
  MeshFileScan& scan_;
  ChunkHeader c_{};
  std::string what_;
  std::uint64_t count_ = 0;
  std::size_t intSize_ = 1, realSize_ = 0;
  bool havePos_ = false, haveFaceTopo_ = false, haveHalfedgeTopo_ = false, haveVertexTopo_ = false;
};

} // namespace

MeshFileScan parseOm(std::string_view bytes) {
  Cursor in(bytes, 4);
  const OmHeader header = readOmHeader(bytes, in);
  MeshFileScan scan;
  scan.canonicalExtension = "om";
  scan.detail = "OpenMesh OM " + std::to_string(header.version >> 5) + "." +
                std::to_string(header.version & 0x1f);
  scan.canonical.assign(bytes.data(), bytes.size());
  scan.vertices = header.nv;
  scan.faces = header.nf;
  ChunkReader(header, in, scan).readAll();
  return scan;
}

} // namespace qv
