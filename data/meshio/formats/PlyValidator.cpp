#include "meshio/formats/PlyValidator.h"

#include "mesh/FaceList.h"
#include "meshio/formats/LittleEndian.h"
#include "meshio/formats/PlyHeader.h"
#include "meshio/formats/PlyValueReader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace qv {
namespace {

std::string recordName(const PlyElement& e, std::uint64_t i) {
  if (e.name == "vertex" || e.name == "face") {
    return e.name + " " + std::to_string(i);
  }
  return quoted(e.name) + " record " + std::to_string(i);
}

std::string elementPlural(const PlyElement& e) {
  if (e.name == "vertex") {
    return "vertices";
  }
  if (e.name == "face") {
    return "faces";
  }
  return quoted(e.name) + " records";
}

// The fixed part of one record: bytes (binary) or tokens (ASCII).
std::uint64_t minimumRecord(const PlyElement& e, bool binary) {
  std::uint64_t n = 0;
  for (const PlyProperty& p : e.properties) {
    n += binary ? plyTypeSize(p.isList ? p.countType : p.type) : 1;
  }
  return n;
}

void appendFloat(std::string& out, float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  appendLE32(out, bits);
}

int scalarIndex(const PlyElement& e, std::string_view name) {
  const int i = e.indexOf(name);
  return (i >= 0 && !e.properties[static_cast<std::size_t>(i)].isList) ? i : -1;
}

[[noreturn]] void endOfData(const PlyElement& e, std::uint64_t record) {
  throw MeshFormatError("PLY data ends inside " + recordName(e, record) + " (the header declares " +
                        std::to_string(e.count) + " " + elementPlural(e) + ")");
}

unsigned char colorByte(const PlyValue& v, PlyType type) {
  if (v.status != NumberStatus::Ok) {
    return 0;
  }
  const double scaled = plyTypeIsInteger(type) ? v.real : v.real * 255.0;
  return static_cast<unsigned char>(std::clamp(scaled, 0.0, 255.0));
}

struct VertexLayout {
  int xyz[3] = {-1, -1, -1};
  int normal[3] = {-1, -1, -1};
  int color[3] = {-1, -1, -1};
  bool normals = false;
  bool colors = false;
};

VertexLayout vertexLayout(const PlyElement& vertex) {
  VertexLayout l;
  const char* axes[3] = {"x", "y", "z"};
  const char* normalNames[3] = {"nx", "ny", "nz"};
  const char* colorNames[3] = {"red", "green", "blue"};
  const char* diffuseNames[3] = {"diffuse_red", "diffuse_green", "diffuse_blue"};
  for (int c = 0; c < 3; ++c) {
    l.xyz[c] = scalarIndex(vertex, axes[c]);
    if (l.xyz[c] < 0) {
      throw MeshFormatError(std::string("PLY vertex element has no scalar '") + axes[c] +
                            "' property");
    }
    l.normal[c] = scalarIndex(vertex, normalNames[c]);
    l.color[c] = scalarIndex(vertex, colorNames[c]);
    if (l.color[c] < 0) {
      l.color[c] = scalarIndex(vertex, diffuseNames[c]);
    }
  }
  l.normals = l.normal[0] >= 0 && l.normal[1] >= 0 && l.normal[2] >= 0;
  l.colors = l.color[0] >= 0 && l.color[1] >= 0 && l.color[2] >= 0;
  return l;
}

} // namespace

MeshFileScan validatePly(std::string_view bytes) {
  const PlyHeader header = parsePlyHeader(bytes);
  MeshFileScan scan;
  scan.canonicalExtension = "ply";
  scan.detail = header.encoding == PlyEncoding::Ascii                ? "ASCII PLY"
                : header.encoding == PlyEncoding::BinaryLittleEndian ? "binary little-endian PLY"
                                                                     : "binary big-endian PLY";

  const PlyElement* vertex = header.find("vertex");
  if (vertex == nullptr) {
    throw MeshFormatError("PLY header declares no vertex element");
  }
  const VertexLayout layout = vertexLayout(*vertex);
  const PlyElement* face = header.find("face");
  int indicesAt = -1;
  if (face != nullptr) {
    indicesAt = face->indexOf("vertex_indices");
    if (indicesAt < 0) {
      indicesAt = face->indexOf("vertex_index");
    }
    if (indicesAt < 0 || !face->properties[static_cast<std::size_t>(indicesAt)].isList) {
      throw MeshFormatError("PLY face element has no 'vertex_indices' list property");
    }
    const PlyType itemType = face->properties[static_cast<std::size_t>(indicesAt)].type;
    if (!plyTypeIsInteger(itemType)) {
      throw MeshFormatError(std::string("PLY face vertex_indices are stored as ") +
                            plyTypeName(itemType) + "; vertex indices must be integers");
    }
  }
  const PlyElement* strips = header.find("tristrips");
  if (strips != nullptr && strips->count > 0) {
    if (face == nullptr || face->count == 0) {
      throw MeshFormatError("PLY element 'tristrips' holds triangle strips, which are not "
                            "supported; quatview reads PLY 'face' elements only");
    }
    scan.warnings.push_back("element 'tristrips' ignored: triangle strips are not supported");
  }
  if (vertex->count == 0) {
    throw MeshFormatError("contains no vertices (the header declares 0)");
  }
  if (vertex->count > static_cast<std::uint64_t>(INT_MAX)) {
    throw MeshFormatError("header declares " + std::to_string(vertex->count) +
                          " vertices, more than OpenMesh can index");
  }
  const std::uint64_t nv = vertex->count;

  // Header counts against the size of the data, before anything is reserved.
  PlyValueReader reader(bytes.substr(header.dataOffset), header.encoding);
  std::size_t last = 0;
  for (std::size_t i = 0; i < header.elements.size(); ++i) {
    if (&header.elements[i] == vertex || &header.elements[i] == face) {
      last = i;
    }
  }
  std::uint64_t room = reader.remaining();
  for (std::size_t i = 0; i <= last; ++i) {
    const PlyElement& e = header.elements[i];
    if (e.count == 0) {
      continue;
    }
    const std::uint64_t min = minimumRecord(e, reader.binary());
    if (e.count > room / min) {
      throw MeshFormatError("header declares " + std::to_string(e.count) + " " + elementPlural(e) +
                            " but the file has room for at most " + std::to_string(room / min));
    }
    room -= e.count * min;
  }

  std::vector<float> points, normals;
  std::vector<unsigned char> colors;
  points.reserve(3 * nv);
  std::string faceBytes;
  FaceList faceList;
  std::vector<std::uint32_t> indices;
  PlyValue value;
  for (std::size_t ei = 0; ei <= last; ++ei) {
    const PlyElement& e = header.elements[ei];
    const bool isVertex = &e == vertex;
    const bool isFace = &e == face;
    for (std::uint64_t r = 0; r < e.count; ++r) {
      float xyz[3] = {0, 0, 0};
      float n[3] = {0, 0, 0};
      unsigned char rgb[3] = {0, 0, 0};
      for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
        const PlyProperty& p = e.properties[pi];
        const int at = static_cast<int>(pi);
        if (p.isList) {
          if (!reader.read(p.countType, value)) {
            endOfData(e, r);
          }
          if (value.status != NumberStatus::Ok || value.integer < 0) {
            throw MeshFormatError(recordName(e, r) + " has an invalid list length '" +
                                  value.text() + "' for " + quoted(p.name));
          }
          const auto count = static_cast<std::uint64_t>(value.integer);
          if (!(isFace && at == indicesAt)) {
            if (!reader.skip(p.type, count)) {
              endOfData(e, r);
            }
            continue;
          }
          const std::uint64_t perItem = reader.binary() ? plyTypeSize(p.type) : 1;
          if (count > reader.remaining() / perItem) {
            throw MeshFormatError(recordName(e, r) + " says it has " + std::to_string(count) +
                                  " vertices but the file ends first");
          }
          indices.clear();
          appendLE32(faceBytes, static_cast<std::uint32_t>(count));
          for (std::uint64_t j = 0; j < count; ++j) {
            reader.read(p.type, value);
            if (value.status != NumberStatus::Ok) {
              throw MeshFormatError(recordName(e, r) + " has an invalid vertex index '" +
                                    value.text() + "'");
            }
            if (value.integer < 0 || static_cast<std::uint64_t>(value.integer) >= nv) {
              throw MeshFormatError(recordName(e, r) + " refers to vertex " +
                                    std::to_string(value.integer) + " but there are " +
                                    counted(nv, "vertex", "vertices"));
            }
            indices.push_back(static_cast<std::uint32_t>(value.integer));
            appendLE32(faceBytes, static_cast<std::uint32_t>(value.integer));
          }
          faceList.add(indices, FaceList::Repeats::Drop);
          continue;
        }
        if (!reader.read(p.type, value)) {
          endOfData(e, r);
        }
        if (value.status == NumberStatus::Invalid) {
          throw MeshFormatError(recordName(e, r) + " has an invalid value '" + value.text() +
                                "' for property " + quoted(p.name) + " (" + plyTypeName(p.type) +
                                ")");
        }
        if (!isVertex) {
          continue;
        }
        for (int c = 0; c < 3; ++c) {
          if (at == layout.xyz[c]) {
            if (value.status == NumberStatus::NonFinite) {
              throw MeshFormatError(recordName(e, r) + " has a non-finite coordinate (" +
                                    value.text() + ")");
            }
            if (value.status == NumberStatus::OutOfRange ||
                std::fabs(value.real) > std::numeric_limits<float>::max()) {
              throw MeshFormatError(recordName(e, r) +
                                    " has a coordinate outside the float range (" + value.text() +
                                    ")");
            }
            xyz[c] = static_cast<float>(value.real);
          } else if (layout.normals && at == layout.normal[c]) {
            if (value.status != NumberStatus::Ok ||
                std::fabs(value.real) > std::numeric_limits<float>::max()) {
              throw MeshFormatError(recordName(e, r) + " has a non-finite normal (" + value.text() +
                                    ")");
            }
            n[c] = static_cast<float>(value.real);
          } else if (layout.colors && at == layout.color[c]) {
            rgb[c] = colorByte(value, p.type);
          }
        }
      }
      if (isVertex) {
        points.insert(points.end(), xyz, xyz + 3);
        if (layout.normals) {
          normals.insert(normals.end(), n, n + 3);
        }
        if (layout.colors) {
          colors.insert(colors.end(), rgb, rgb + 3);
        }
      }
    }
  }

  scan.vertices = nv;
  scan.faces = faceList.faces();
  scan.degenerateFaces = faceList.degenerate();
  scan.unreferencedVertices = faceList.unreferenced(nv);
  scan.countNonManifoldEdges = [list = std::make_shared<FaceList>(std::move(faceList))] {
    return list->nonManifoldEdges();
  };
  scan.normals = layout.normals;
  scan.colors = layout.colors;

  std::string& out = scan.canonical;
  out = "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(nv) +
        "\nproperty float x\nproperty float y\nproperty float z\n";
  if (layout.normals) {
    out += "property float nx\nproperty float ny\nproperty float nz\n";
  }
  if (layout.colors) {
    out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  }
  // OpenMesh finds the data 12 bytes after the token before end_header, so
  // the header must end in exactly "<token>\nend_header\n".
  out += "element face " + std::to_string(scan.faces) +
         "\nproperty list int int vertex_indices\nend_header\n";
  out.reserve(out.size() + nv * 27 + faceBytes.size());
  for (std::uint64_t i = 0; i < nv; ++i) {
    for (int c = 0; c < 3; ++c) {
      appendFloat(out, points[3 * i + static_cast<std::size_t>(c)]);
    }
    if (layout.normals) {
      for (int c = 0; c < 3; ++c) {
        appendFloat(out, normals[3 * i + static_cast<std::size_t>(c)]);
      }
    }
    if (layout.colors) {
      for (int c = 0; c < 3; ++c) {
        out += static_cast<char>(colors[3 * i + static_cast<std::size_t>(c)]);
      }
    }
  }
  out += faceBytes;
  return scan;
}

} // namespace qv
