#include "meshio/formats/OmValidator.h"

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

} // namespace

MeshFileScan validateOm(std::string_view bytes) {
  if (bytes.size() < 16) {
    throw MeshFormatError("is too short for an OpenMesh .om file (" + std::to_string(bytes.size()) +
                          " bytes; the header alone is 16)");
  }
  if (bytes[0] != 'O' || bytes[1] != 'M') {
    throw MeshFormatError("does not start with the OpenMesh 'OM' signature");
  }
  const char meshType = bytes[2];
  if (meshType != 'T' && meshType != 'Q' && meshType != 'P') {
    throw MeshFormatError("has an unknown OM mesh type " + std::to_string(int(meshType)));
  }
  const auto version = static_cast<std::uint8_t>(bytes[3]);
  if (version > kMaxVersion) {
    throw MeshFormatError("uses .om version " + std::to_string(version >> 5) + "." +
                          std::to_string(version & 0x1f) + "; this OpenMesh reads up to 2.2");
  }
  const bool halfedgeFormat = (version >> 5) >= 2;
  Cursor in(bytes, 4);
  const std::uint64_t nv = in.unsignedLE(4), nf = in.unsignedLE(4), ne = in.unsignedLE(4);
  const std::uint64_t room = bytes.size() - 16;
  // Least bytes per element: 3 floats per vertex, one index per face, six per edge.
  if (nv > room / 12) {
    throw MeshFormatError("header declares " + std::to_string(nv) +
                          " vertices but the file has room for at most " +
                          std::to_string(room / 12));
  }
  if (nf > room) {
    throw MeshFormatError("header declares " + std::to_string(nf) +
                          " faces but the file has room for at most " + std::to_string(room));
  }
  if (halfedgeFormat && ne > room / 6) {
    throw MeshFormatError("header declares " + std::to_string(ne) +
                          " edges but the file has room for at most " + std::to_string(room / 6));
  }
  if (nv == 0) {
    throw MeshFormatError("contains no vertices (the header declares 0)");
  }
  const std::uint64_t nh = 2 * ne;

  MeshFileScan scan;
  scan.canonicalExtension = "om";
  scan.detail =
      "OpenMesh OM " + std::to_string(version >> 5) + "." + std::to_string(version & 0x1f);
  scan.canonical.assign(bytes.data(), bytes.size());
  scan.vertices = nv;
  scan.faces = nf;

  bool havePos = false, haveFaceTopo = false, haveHalfedgeTopo = false, haveVertexTopo = false;
  for (std::size_t chunk = 0; in.left() >= 2; ++chunk) {
    const std::uint64_t raw = in.unsignedLE(2);
    const ChunkHeader h{((raw >> 1) & 1) != 0, unsigned((raw >> 2) & 7), unsigned((raw >> 5) & 15),
                        unsigned((raw >> 11) & 7), unsigned((raw >> 14) & 3)};
    if (h.entity == kSentinel) {
      break;
    }
    const std::string what = "OM chunk " + std::to_string(chunk) + " (" + entityName(h.entity) +
                             " " + typeName(h.type) + ")";
    auto need = [&](std::uint64_t n) {
      if (n > in.left()) {
        throw MeshFormatError(what + " runs past the end of the file (needs " + std::to_string(n) +
                              " bytes, " + std::to_string(in.left()) + " left)");
      }
    };
    auto needPositions = [&] {
      if (!havePos) {
        throw MeshFormatError(what + " comes before the vertex positions");
      }
    };
    auto needFaces = [&] {
      if (!haveFaceTopo && nf > 0) {
        throw MeshFormatError(what + " comes before the face topology");
      }
    };
    if (h.named) {
      need(1);
      const std::size_t len = in.unsignedLE(1);
      need(len);
      in.skip(len);
    }
    const std::uint64_t count = h.entity == kVertex ? nv
                                : h.entity == kFace ? nf
                                : h.entity == kEdge ? ne
                                : h.entity == kMesh ? 1
                                                    : nh;
    if (h.type == kCustom) {
      if (h.entity != kVertex && h.entity != kFace && h.entity != kEdge && h.entity != kHalfedge &&
          h.entity != kMesh) {
        throw MeshFormatError(what + " has an unknown entity " + std::to_string(h.entity));
      }
      if (h.entity == kVertex) {
        needPositions();
      } else if (h.entity == kFace) {
        needFaces();
      }
      if (version > ((2 << 5) | 1)) { // 2.2 stores the property's type name
        need(1);
        const std::size_t len = in.unsignedLE(1);
        need(len);
        in.skip(len);
      }
      need(4);
      const std::size_t block = in.unsignedLE(4);
      need(block);
      in.skip(block);
      continue;
    }
    const std::size_t intSize = std::size_t(1) << h.bits;
    const std::size_t realSize = h.bits == 0 ? 4 : h.bits == 1 ? 8 : 0;
    // OpenMesh asserts each standard property's dimension (a failed assert
    // aborts the process): refuse any other here.
    auto requireDimensions = [&](unsigned dims, const char* kind) {
      if (h.dim + 1 != dims) {
        throw MeshFormatError(what + " stores " + kind + " with " + std::to_string(h.dim + 1) +
                              " components; OpenMesh reads only " + std::to_string(dims));
      }
    };
    auto vectors = [&](std::size_t elementBytes) {
      if (count > 0 && elementBytes > in.left() / count) {
        need(count * elementBytes); // throws with the sizes
      }
      in.skip(count * elementBytes);
    };
    if (h.entity == kVertex && h.type == kPos) {
      if (havePos) {
        throw MeshFormatError(what + " repeats the vertex positions");
      }
      if (realSize == 0 || h.dim != 2) {
        throw MeshFormatError(what + " stores positions in an unsupported layout");
      }
      need(count * 3 * realSize);
      for (std::uint64_t v = 0; v < count; ++v) {
        for (int c = 0; c < 3; ++c) {
          const std::uint64_t bits = in.unsignedLE(realSize);
          double d = 0.0;
          if (realSize == 4) {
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
      havePos = true;
    } else if ((h.entity == kVertex || h.entity == kFace) && h.type == kNormal) {
      h.entity == kVertex ? needPositions() : needFaces();
      if (realSize == 0) {
        throw MeshFormatError(what + " stores normals in an unsupported layout");
      }
      requireDimensions(3, "normals");
      scan.normals = scan.normals || h.entity == kVertex;
      vectors(3 * realSize);
    } else if ((h.entity == kVertex || h.entity == kFace) && h.type == kColor) {
      h.entity == kVertex ? needPositions() : needFaces();
      requireDimensions(3, "colours");
      scan.colors = scan.colors || h.entity == kVertex;
      vectors(3);
    } else if (h.type == kStatus && h.entity != kMesh) {
      if (h.entity == kVertex) {
        needPositions();
      } else if (h.entity == kFace) {
        needFaces();
      }
      requireDimensions(1, "status flags");
      vectors(4);
    } else if (h.type == kTexcoord && (h.entity == kVertex || h.entity == kHalfedge)) {
      if (h.entity == kVertex) {
        needPositions();
      }
      requireDimensions(2, "texture coordinates");
      vectors(8);
    } else if (h.type == kTopology && h.entity == kVertex) {
      needPositions();
      if (haveVertexTopo) {
        throw MeshFormatError(what + " repeats the vertex topology");
      }
      need(count * intSize);
      for (std::uint64_t v = 0; v < count; ++v) {
        const long long he = in.signedLE(intSize);
        if (he < -1 || (he >= 0 && static_cast<std::uint64_t>(he) >= nh)) {
          throw MeshFormatError("vertex " + std::to_string(v) + " refers to halfedge " +
                                std::to_string(he) + " but there are " + std::to_string(nh) +
                                " halfedges");
        }
      }
      haveVertexTopo = true;
    } else if (h.type == kTopology && h.entity == kHalfedge) {
      if (haveHalfedgeTopo) {
        throw MeshFormatError(what + " repeats the halfedge topology");
      }
      need(ne * 6 * intSize);
      for (std::uint64_t i = 0; i < nh; ++i) {
        const long long next = in.signedLE(intSize);
        const long long to = in.signedLE(intSize);
        const long long face = in.signedLE(intSize);
        const std::string he = "halfedge " + std::to_string(i);
        if (next < 0 || static_cast<std::uint64_t>(next) >= nh) {
          throw MeshFormatError(he + " has next halfedge " + std::to_string(next) +
                                " but there are " + std::to_string(nh) + " halfedges");
        }
        if (to < 0 || static_cast<std::uint64_t>(to) >= nv) {
          throw MeshFormatError(he + " points to vertex " + std::to_string(to) + " but there are " +
                                std::to_string(nv) + " vertices");
        }
        if (face < -1 || (face >= 0 && static_cast<std::uint64_t>(face) >= nf)) {
          throw MeshFormatError(he + " belongs to face " + std::to_string(face) +
                                " but there are " + std::to_string(nf) + " faces");
        }
      }
      haveHalfedgeTopo = true;
    } else if (h.type == kTopology && h.entity == kFace) {
      needPositions();
      if (haveFaceTopo) {
        throw MeshFormatError(what + " repeats the face topology");
      }
      for (std::uint64_t f = 0; f < nf; ++f) {
        if (!halfedgeFormat) {
          // Before 2.0: vertex index lists ('P' meshes store each length).
          std::uint64_t n = meshType == 'T' ? 3 : 4;
          if (meshType == 'P') {
            need(2);
            n = in.unsignedLE(2);
          }
          need(n * intSize);
          for (std::uint64_t j = 0; j < n; ++j) {
            const std::uint64_t v = in.unsignedLE(intSize);
            if (v >= nv) {
              throw MeshFormatError("face " + std::to_string(f) + " refers to vertex " +
                                    std::to_string(v) + " but there are " + std::to_string(nv) +
                                    " vertices");
            }
          }
          continue;
        }
        need(intSize);
        const long long he = in.signedLE(intSize);
        if (he < 0 || static_cast<std::uint64_t>(he) >= nh) {
          throw MeshFormatError("face " + std::to_string(f) + " refers to halfedge " +
                                std::to_string(he) + " but there are " + std::to_string(nh) +
                                " halfedges");
        }
      }
      haveFaceTopo = true;
    } else {
      throw MeshFormatError(what + " is a chunk this reader cannot skip safely");
    }
  }
  if (!havePos) {
    throw MeshFormatError("has no vertex position chunk");
  }
  if (halfedgeFormat && nf > 0 && (!haveFaceTopo || !haveHalfedgeTopo)) {
    throw MeshFormatError("declares faces but has no face or halfedge topology chunk");
  }
  return scan;
}

} // namespace qv
