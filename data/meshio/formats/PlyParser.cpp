// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/PlyParser.h"

#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/PlyCommonLayout.h"
#include "meshio/formats/PlyHeader.h"
#include "meshio/formats/PlyValueReader.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>

namespace qv {
namespace {

std::string recordName(const PlyElement& e, std::uint64_t i) {
  if (e.name == "vertex" || e.name == "face") {
    return e.name + " " + std::to_string(i);
  }
  return qv::quoted(e.name) + " record " + std::to_string(i);
}

std::string elementPlural(const PlyElement& e) {
  if (e.name == "vertex") {
    return "vertices";
  }
  if (e.name == "face") {
    return "faces";
  }
  return qv::quoted(e.name) + " records";
}

// The fixed part of one record: bytes (binary) or tokens (ASCII).
std::uint64_t minimumRecord(const PlyElement& e, bool binary) {
  std::uint64_t n = 0;
  for (const PlyProperty& p : e.properties) {
    n += binary ? plyTypeSize(p.isList ? p.countType : p.type) : 1;
  }
  return n;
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
  // Every other scalar property (quality, intensity, confidence, ...): kept
  // as a point field each.
  std::vector<int> extras;
};

bool isColorPart(const std::string& name) {
  return name == "red" || name == "green" || name == "blue" || name == "alpha" ||
         name == "diffuse_red" || name == "diffuse_green" || name == "diffuse_blue" ||
         name == "diffuse_alpha";
}

// The scalar properties of an element not in `used`, in header order.
std::vector<int> otherScalars(const PlyElement& e, const std::vector<int>& used, bool colors) {
  std::vector<int> out;
  for (std::size_t i = 0; i < e.properties.size(); ++i) {
    const PlyProperty& p = e.properties[i];
    const int at = static_cast<int>(i);
    if (p.isList || std::find(used.begin(), used.end(), at) != used.end() ||
        (colors && isColorPart(p.name))) {
      continue;
    }
    out.push_back(at);
  }
  return out;
}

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
  std::vector<int> used(l.xyz, l.xyz + 3);
  if (l.normals) {
    used.insert(used.end(), l.normal, l.normal + 3);
  }
  l.extras = otherScalars(vertex, used, l.colors);
  return l;
}

// The elements quatview reads and where their index lists are.
struct PlyElements {
  const PlyElement* vertex = nullptr;
  const PlyElement* face = nullptr; // may be absent: a point cloud
  int indicesAt = -1;               // the face's vertex_indices property
  // Stanford-style triangle strips (igea.ply): one index list per record,
  // -1 restarts the strip. Read beside faces, as MeshLab and VTK do.
  const PlyElement* strips = nullptr;
  int stripIndicesAt = -1;
  std::vector<int> faceExtras; // the face's scalar properties: a cell field each
  VertexLayout layout;
  std::size_t last = 0; // the last element read; later ones are never touched
};

// Where an element's integer list of vertex indices is; throws if it has none.
int indexList(const PlyElement& e, const char* what) {
  int at = e.indexOf("vertex_indices");
  if (at < 0) {
    at = e.indexOf("vertex_index");
  }
  if (at < 0 || !e.properties[static_cast<std::size_t>(at)].isList) {
    throw MeshFormatError(std::string("PLY ") + what +
                          " element has no 'vertex_indices' list property");
  }
  const PlyType itemType = e.properties[static_cast<std::size_t>(at)].type;
  if (!plyTypeIsInteger(itemType)) {
    throw MeshFormatError(std::string("PLY ") + what + " vertex_indices are stored as " +
                          plyTypeName(itemType) + "; vertex indices must be integers");
  }
  return at;
}

// Step 1: what the header declares, checked before any data is read.
PlyElements findElements(const PlyHeader& header) {
  PlyElements el;
  el.vertex = header.find("vertex");
  if (el.vertex == nullptr) {
    throw MeshFormatError("PLY header declares no vertex element");
  }
  el.layout = vertexLayout(*el.vertex);
  el.face = header.find("face");
  if (el.face != nullptr) {
    el.indicesAt = indexList(*el.face, "face");
    el.faceExtras = otherScalars(*el.face, {}, false);
  }
  el.strips = header.find("tristrips");
  if (el.strips != nullptr) {
    el.stripIndicesAt = indexList(*el.strips, "tristrips");
  }
  if (el.vertex->count == 0) {
    throw MeshFormatError("contains no vertices (the header declares 0)");
  }
  if (el.vertex->count > static_cast<std::uint64_t>(INT_MAX)) {
    throw MeshFormatError("header declares " + std::to_string(el.vertex->count) +
                          " vertices, more than OpenMesh can index");
  }
  for (std::size_t i = 0; i < header.elements.size(); ++i) {
    if (&header.elements[i] == el.vertex || &header.elements[i] == el.face ||
        &header.elements[i] == el.strips) {
      el.last = i;
    }
  }
  return el;
}

// Step 2: the header's counts against the size of the data, before anything
// is reserved (a 70-byte file cannot make us allocate for 10^9 vertices).
void checkRoom(const PlyHeader& header, const PlyElements& el, const PlyValueReader& reader) {
  std::uint64_t room = reader.remaining();
  for (std::size_t i = 0; i <= el.last; ++i) {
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
}

// What the records hold, as read once.
struct PlyData {
  MeshArrays arrays;
  std::size_t shortFaces = 0; // face records of fewer than 3 corners
  FieldList fields;           // the vertex extras, then the face extras
};

// Fields for an element's extra properties; fieldOf[property] is the field's
// index in `fields` (-1 for the others).
std::vector<int> addFields(const PlyElement& e, const std::vector<int>& extras,
                           FieldAssociation association, FieldList& fields) {
  std::vector<int> fieldOf(e.properties.size(), -1);
  for (const int at : extras) {
    FieldArray f;
    f.name = e.properties[static_cast<std::size_t>(at)].name;
    f.association = association;
    fieldOf[static_cast<std::size_t>(at)] = static_cast<int>(fields.size());
    fields.push_back(std::move(f));
  }
  return fieldOf;
}

// An index list of `count` items must fit in what is left of the data
// (`what` names its items in the message).
void checkListRoom(const PlyValueReader& reader, const PlyElement& e, std::uint64_t r,
                   const PlyProperty& p, std::uint64_t count, const char* what) {
  const std::uint64_t perItem = reader.binary() ? plyTypeSize(p.type) : 1;
  if (count > reader.remaining() / perItem) {
    throw MeshFormatError(recordName(e, r) + " says it has " + std::to_string(count) + " " + what +
                          " but the file ends first");
  }
}

// One vertex index of a list, checked against the vertex count; -1 when
// `restart` allows it (a strip's restart), returned as is.
std::int64_t readVertexIndex(PlyValueReader& reader, const PlyElement& e, std::uint64_t r,
                             const PlyProperty& p, std::uint64_t nv, bool restart) {
  PlyValue value;
  reader.read(p.type, value);
  if (value.status != NumberStatus::Ok) {
    throw MeshFormatError(recordName(e, r) + " has an invalid vertex index '" + value.text() + "'");
  }
  if (restart && value.integer == -1) {
    return -1;
  }
  if (value.integer < 0 || static_cast<std::uint64_t>(value.integer) >= nv) {
    throw MeshFormatError(recordName(e, r) + " refers to vertex " + std::to_string(value.integer) +
                          " but there are " + counted(nv, "vertex", "vertices"));
  }
  return value.integer;
}

// One face's index list: every index checked against the vertex count.
void readFaceIndices(PlyValueReader& reader, const PlyElement& e, std::uint64_t r,
                     const PlyProperty& p, std::uint64_t count, std::uint64_t nv, PlyData& data,
                     std::vector<std::uint32_t>& indices) {
  checkListRoom(reader, e, r, p, count, "vertices");
  indices.clear();
  for (std::uint64_t j = 0; j < count; ++j) {
    indices.push_back(static_cast<std::uint32_t>(readVertexIndex(reader, e, r, p, nv, false)));
  }
  // A face of fewer than 3 corners is no face to any reader (the face list
  // counts it as dropped); keeping it out bounds the arrays by the data.
  if (indices.size() >= 3) {
    data.arrays.addFace(indices.data(), indices.size());
  } else {
    ++data.shortFaces;
  }
}

// One strip's index list (-1 restarts it) as triangles: (s0 s1 s2), (s2 s1
// s3), (s2 s3 s4), ... so every triangle keeps the strip's orientation. The
// degenerate triangles strips use to turn corners are joins, not faces: they
// are left out without a word.
void readStripIndices(PlyValueReader& reader, const PlyElement& e, std::uint64_t r,
                      const PlyProperty& p, std::uint64_t count, std::uint64_t nv, PlyData& data,
                      std::vector<std::uint32_t>& run) {
  checkListRoom(reader, e, r, p, count, "strip indices");
  run.clear();
  std::uint32_t tri[3];
  for (std::uint64_t j = 0; j < count; ++j) {
    const std::int64_t index = readVertexIndex(reader, e, r, p, nv, true);
    if (index == -1) {
      run.clear();
      continue;
    }
    run.push_back(static_cast<std::uint32_t>(index));
    const std::size_t k = run.size();
    if (k < 3) {
      continue;
    }
    const bool odd = (k - 3) % 2 == 1;
    tri[0] = run[k - (odd ? 2 : 3)];
    tri[1] = run[k - (odd ? 3 : 2)];
    tri[2] = run[k - 1];
    if (tri[0] != tri[1] && tri[1] != tri[2] && tri[0] != tri[2]) {
      data.arrays.addFace(tri, 3);
    }
    // Only the last two matter from here on: the run stays small.
    if (k > 64) {
      run.erase(run.begin(), run.end() - 2);
      if ((k - 2) % 2 == 1) { // keep the parity of the next triangle
        run.insert(run.begin(), run.front());
      }
    }
  }
}

// A vertex's scalar at property `at`, into its position, normal or colour.
void takeVertexValue(const PlyValue& value, const PlyProperty& p, int at, const VertexLayout& l,
                     const std::string& record, float xyz[3], float n[3], unsigned char rgb[3]) {
  for (int c = 0; c < 3; ++c) {
    if (at == l.xyz[c]) {
      if (value.status == NumberStatus::NonFinite) {
        throw MeshFormatError(record + " has a non-finite coordinate (" + value.text() + ")");
      }
      if (value.status == NumberStatus::OutOfRange ||
          std::fabs(value.real) > std::numeric_limits<float>::max()) {
        throw MeshFormatError(record + " has a coordinate outside the float range (" +
                              value.text() + ")");
      }
      xyz[c] = static_cast<float>(value.real);
    } else if (l.normals && at == l.normal[c]) {
      if (value.status != NumberStatus::Ok ||
          std::fabs(value.real) > std::numeric_limits<float>::max()) {
        throw MeshFormatError(record + " has a non-finite normal (" + value.text() + ")");
      }
      n[c] = static_cast<float>(value.real);
    } else if (l.colors && at == l.color[c]) {
      rgb[c] = colorByte(value, p.type);
    }
  }
}

// Step 3: every record up to the last element read, checked value by value.
PlyData readRecords(const PlyHeader& header, const PlyElements& el, PlyValueReader& reader) {
  const std::uint64_t nv = el.vertex->count;
  PlyData data;
  data.arrays.points.reserve(3 * nv);
  if (el.layout.normals) {
    data.arrays.normals.reserve(3 * nv);
  }
  if (el.layout.colors) {
    data.arrays.colors.reserve(3 * nv);
  }
  if (el.face != nullptr && el.indicesAt >= 0) {
    // Exact for triangles, but never more than the data could hold: a face
    // count is only checked at one byte per face (checkRoom).
    const PlyType item = el.face->properties[static_cast<std::size_t>(el.indicesAt)].type;
    const std::uint64_t fit = reader.remaining() / (reader.binary() ? plyTypeSize(item) : 2);
    data.arrays.faceIndices.reserve(static_cast<std::size_t>(std::min(3 * el.face->count, fit)));
  }
  const std::vector<int> vertexField =
      addFields(*el.vertex, el.layout.extras, FieldAssociation::Point, data.fields);
  for (FieldArray& f : data.fields) {
    f.values.reserve(static_cast<std::size_t>(nv));
  }
  // Face values follow the faces kept in the arrays; with strips in the file
  // those interleave with faces no record describes, so they are not kept.
  std::vector<int> faceField;
  if (el.face != nullptr && el.strips == nullptr) {
    faceField = addFields(*el.face, el.faceExtras, FieldAssociation::Cell, data.fields);
  }
  std::vector<double> faceValues(el.faceExtras.size());
  std::vector<std::uint32_t> indices;
  PlyValue value;
  for (std::size_t ei = 0; ei <= el.last; ++ei) {
    const PlyElement& e = header.elements[ei];
    const bool isVertex = &e == el.vertex;
    const bool isFace = &e == el.face;
    const bool isStrips = &e == el.strips;
    const std::vector<int>* fieldOf = isVertex ? &vertexField : isFace ? &faceField : nullptr;
    if (fieldOf != nullptr && fieldOf->empty()) {
      fieldOf = nullptr;
    }
    for (std::uint64_t r = 0; r < e.count; ++r) {
      const std::size_t facesBefore = data.arrays.faceCount();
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
                                  value.text() + "' for " + qv::quoted(p.name));
          }
          const auto count = static_cast<std::uint64_t>(value.integer);
          if (isFace && at == el.indicesAt) {
            readFaceIndices(reader, e, r, p, count, nv, data, indices);
          } else if (isStrips && at == el.stripIndicesAt) {
            readStripIndices(reader, e, r, p, count, nv, data, indices);
          } else if (!reader.skip(p.type, count)) {
            endOfData(e, r);
          }
          continue;
        }
        if (!reader.read(p.type, value)) {
          endOfData(e, r);
        }
        if (value.status == NumberStatus::Invalid) {
          throw MeshFormatError(recordName(e, r) + " has an invalid value '" + value.text() +
                                "' for property " + qv::quoted(p.name) + " (" +
                                plyTypeName(p.type) + ")");
        }
        if (isVertex) {
          takeVertexValue(value, p, at, el.layout, recordName(e, r), xyz, n, rgb);
        }
        if (fieldOf != nullptr && (*fieldOf)[pi] >= 0) {
          // NaN and inf stay what they are: the colouring shows them apart.
          const auto k = static_cast<std::size_t>((*fieldOf)[pi]);
          if (isVertex) {
            data.fields[k].values.push_back(value.real);
          } else {
            faceValues[k - el.layout.extras.size()] = value.real;
          }
        }
      }
      if (isFace && fieldOf != nullptr && data.arrays.faceCount() > facesBefore) {
        for (std::size_t k = 0; k < faceValues.size(); ++k) {
          data.fields[el.layout.extras.size() + k].values.push_back(faceValues[k]);
        }
      }
      if (isVertex) {
        MeshArrays& a = data.arrays;
        a.points.insert(a.points.end(), xyz, xyz + 3);
        if (el.layout.normals) {
          a.normals.insert(a.normals.end(), n, n + 3);
        }
        if (el.layout.colors) {
          a.colors.insert(a.colors.end(), rgb, rgb + 3);
        }
      }
    }
  }
  return data;
}

} // namespace

MeshFileScan parsePly(std::string_view bytes) {
  const PlyHeader header = parsePlyHeader(bytes);
  MeshFileScan scan;
  scan.canonicalExtension = "ply";
  scan.detail = header.encoding == PlyEncoding::Ascii                ? "ASCII PLY"
                : header.encoding == PlyEncoding::BinaryLittleEndian ? "binary little-endian PLY"
                                                                     : "binary big-endian PLY";
  const PlyElements el = findElements(header);
  PlyValueReader reader(bytes.substr(header.dataOffset), header.encoding);
  checkRoom(header, el, reader);
  scan.vertices = el.vertex->count;
  scan.normals = el.layout.normals;
  scan.colors = el.layout.colors;
  if (std::optional<MeshArrays> arrays =
          readCommonBinaryPly(header, bytes.substr(header.dataOffset))) {
    scan.arrays = std::move(*arrays);
    countArrayFaces(scan, 0);
    return scan;
  }
  PlyData data = readRecords(header, el, reader);

  scan.arrays = std::move(data.arrays);
  scan.fields = std::move(data.fields);
  if (el.strips != nullptr && !el.faceExtras.empty()) {
    scan.warnings.push_back("the face properties were not kept: the file also has triangle strips");
  }
  countArrayFaces(scan, data.shortFaces);
  return scan;
}

} // namespace qv
