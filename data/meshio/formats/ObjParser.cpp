// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/ObjParser.h"

#include "mesh/FaceList.h"
#include "meshio/formats/ObjChunks.h"
#include "meshio/formats/TextScan.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

namespace qv {
namespace {

bool isUnsupportedElement(std::string_view k) {
  static constexpr std::array<std::string_view, 12> kElements = {
      "l", "p", "curv", "curv2", "surf", "parm", "trim", "hole", "scrv", "sp", "end", "bmat"};
  return std::find(kElements.begin(), kElements.end(), k) != kElements.end();
}

// Parses tokens[1..] as reals; `what` names the record for messages.
void parseReals(const std::vector<std::string_view>& tokens, std::size_t maxCount,
                std::vector<float>& out, const std::string& record, const char* valueName) {
  out.clear();
  for (std::size_t i = 1; i < tokens.size() && out.size() < maxCount; ++i) {
    float f = 0.0f;
    const NumberStatus st = parseFloat(tokens[i], f);
    if (st != NumberStatus::Ok) {
      throw MeshFormatError(record + " has " + numberProblem(st, tokens[i], valueName));
    }
    out.push_back(f);
  }
}

struct Reference {
  long long v = 0, t = 0, n = 0; // 0: absent
};

bool parseReference(std::string_view token, Reference& ref) {
  long long r[3];
  if (!splitObjReference(token, r)) {
    return false;
  }
  ref.v = r[0];
  ref.t = r[1];
  ref.n = r[2];
  return true;
}

// Resolves a 1-based or negative (relative) OBJ index to 1-based, or throws.
long long resolve(long long index, std::size_t seenSoFar, std::size_t total, const char* singular,
                  const char* pluralForm, const std::string& record) {
  if (index == 0) {
    throw MeshFormatError(record + " refers to " + singular + " 0; OBJ counts from 1");
  }
  if (index < 0) {
    const long long resolved = static_cast<long long>(seenSoFar) + index + 1;
    if (resolved < 1) {
      throw MeshFormatError(record + " refers to " + singular + " " + std::to_string(index) +
                            " but only " + counted(seenSoFar, singular, pluralForm) +
                            " precede it");
    }
    return resolved;
  }
  if (static_cast<unsigned long long>(index) > total) {
    throw MeshFormatError(record + " refers to " + singular + " " + std::to_string(index) +
                          " but there are " + counted(total, singular, pluralForm));
  }
  return index;
}

// Pass 1: vertex data. OpenMesh also reads all of it before any face.
struct ObjVertexData {
  std::vector<float> positions, colors, normals;
  std::size_t coloredVertices = 0, texcoords = 0;
  std::size_t ignoredElements = 0, unknownLines = 0;
  std::string firstUnknown;
};

ObjVertexData readVertexData(std::string_view text) {
  ObjVertexData d;
  std::vector<float> values;
  std::vector<std::string_view> tokens;
  TextLines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    if (!line.empty() && line.back() == '\\') {
      throw MeshFormatError("line " + std::to_string(lines.lineNumber()) +
                            " ends with '\\'; OBJ line continuation is not supported");
    }
    splitTokens(line, tokens);
    if (tokens.empty()) {
      continue;
    }
    const std::string_view k = tokens[0];
    const std::string at = " (line " + std::to_string(lines.lineNumber()) + ")";
    if (k == "v") {
      const std::string record = "vertex " + std::to_string(d.positions.size() / 3 + 1) + at;
      parseReals(tokens, 7, values, record, "coordinate");
      if (values.size() < 3) {
        throw MeshFormatError(record + " has " +
                              counted(values.size(), "coordinate", "coordinates") +
                              "; a vertex needs 3");
      }
      d.positions.insert(d.positions.end(), values.begin(), values.begin() + 3);
      if (values.size() == 6) { // x y z r g b
        ++d.coloredVertices;
        for (int c = 3; c < 6; ++c) {
          d.colors.push_back(std::clamp(values[static_cast<std::size_t>(c)], 0.0f, 1.0f));
        }
      } else {
        d.colors.insert(d.colors.end(), 3, 0.0f);
      }
    } else if (k == "vn") {
      const std::string record = "normal " + std::to_string(d.normals.size() / 3 + 1) + at;
      parseReals(tokens, 3, values, record, "component");
      if (values.size() < 3) {
        throw MeshFormatError(record + " has " + counted(values.size(), "component", "components") +
                              "; a normal needs 3");
      }
      d.normals.insert(d.normals.end(), values.begin(), values.end());
    } else if (k == "vt") {
      parseReals(tokens, 3, values, "texture coordinate " + std::to_string(d.texcoords + 1) + at,
                 "value");
      ++d.texcoords;
    } else if (k == "f" || k == "fo") {
      // pass 2
    } else if (isUnsupportedElement(k)) {
      ++d.ignoredElements;
    } else if (!isIgnorableObjStatement(k)) {
      if (d.unknownLines++ == 0) {
        d.firstUnknown = "line " + std::to_string(lines.lineNumber()) + " " + quoted(k);
      }
    }
  }
  return d;
}

// Pass 2: faces, with indices resolved against what precedes them.
struct ObjFaces {
  FaceList faceList;
  std::string faceText; // the canonical copy's 'f' lines
  bool anyNormalRef = false;
  std::vector<bool> normalRef, cornerRef; // per vertex
};

ObjFaces readFaces(std::string_view text, std::size_t nv, std::size_t nt, std::size_t nn) {
  ObjFaces f;
  f.normalRef.assign(nv, false);
  f.cornerRef.assign(nv, false);
  std::vector<std::uint32_t> face;
  std::vector<std::string_view> tokens;
  std::size_t seenV = 0, seenT = 0, seenN = 0, faceNumber = 0;
  TextLines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    splitTokens(line, tokens);
    if (tokens.empty()) {
      continue;
    }
    const std::string_view k = tokens[0];
    if (k == "v") {
      ++seenV;
    } else if (k == "vt") {
      ++seenT;
    } else if (k == "vn") {
      ++seenN;
    } else if (k == "f" || k == "fo") {
      ++faceNumber;
      const std::string record = "face " + std::to_string(faceNumber) + " (line " +
                                 std::to_string(lines.lineNumber()) + ")";
      face.clear();
      f.faceText += 'f';
      for (std::size_t i = 1; i < tokens.size(); ++i) {
        Reference ref;
        if (!parseReference(tokens[i], ref)) {
          throw MeshFormatError(record + " has an invalid vertex reference " + quoted(tokens[i]));
        }
        const long long v = resolve(ref.v, seenV, nv, "vertex", "vertices", record);
        if (ref.t != 0) {
          resolve(ref.t, seenT, nt, "texture coordinate", "texture coordinates", record);
        }
        f.faceText += ' ';
        appendNumber(f.faceText, v);
        if (ref.n != 0) {
          const long long n = resolve(ref.n, seenN, nn, "normal", "normals", record);
          f.faceText += "//";
          appendNumber(f.faceText, n);
          f.anyNormalRef = true;
          f.normalRef[static_cast<std::size_t>(v - 1)] = true;
        }
        f.cornerRef[static_cast<std::size_t>(v - 1)] = true;
        face.push_back(static_cast<std::uint32_t>(v - 1));
      }
      f.faceText += '\n';
      f.faceList.add(face, FaceList::Repeats::Remove);
    }
  }
  return f;
}

void addObjWarnings(const ObjVertexData& d, std::size_t nv, std::vector<std::string>& warnings) {
  if (d.coloredVertices > 0 && d.coloredVertices < nv) {
    warnings.push_back("vertex colours ignored: only " + std::to_string(d.coloredVertices) +
                       " of " + std::to_string(nv) + " vertices have them");
  }
  if (d.ignoredElements > 0) {
    warnings.push_back(counted(d.ignoredElements, "line, point or curve element was",
                               "line, point or curve elements were") +
                       " ignored");
  }
  if (d.unknownLines > 0) {
    warnings.push_back(counted(d.unknownLines, "line with an unknown statement was",
                               "lines with unknown statements were") +
                       " ignored (first: " + d.firstUnknown + ")");
  }
}

// The canonical copy: only what OpenMesh needs, in the order it reads it.
std::string canonicalObj(const ObjVertexData& d, const ObjFaces& f, bool colors) {
  const std::size_t nv = d.positions.size() / 3;
  const std::size_t nn = d.normals.size() / 3;
  std::string out;
  out.reserve(f.faceText.size() + d.positions.size() * 12 + d.normals.size() * 12);
  for (std::size_t i = 0; i < nv; ++i) {
    out += 'v';
    for (int c = 0; c < 3; ++c) {
      out += ' ';
      appendNumber(out, d.positions[3 * i + static_cast<std::size_t>(c)]);
    }
    if (colors) {
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        appendNumber(out, d.colors[3 * i + static_cast<std::size_t>(c)]);
      }
    }
    out += '\n';
  }
  if (f.anyNormalRef) {
    for (std::size_t i = 0; i < nn; ++i) {
      out += "vn";
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        appendNumber(out, d.normals[3 * i + static_cast<std::size_t>(c)]);
      }
      out += '\n';
    }
  }
  out += f.faceText;
  return out;
}

} // namespace

MeshFileScan parseObj(std::string_view bytes) {
  const std::string_view text = checkedText(bytes, "OBJ");
  if (std::optional<MeshFileScan> common = parseObjChunks(text)) {
    return std::move(*common);
  }
  return parseObjLines(text);
}

MeshFileScan parseObjLines(std::string_view text) {
  MeshFileScan scan;
  scan.canonicalExtension = "obj";
  scan.detail = "OBJ";
  const ObjVertexData d = readVertexData(text);
  const std::size_t nv = d.positions.size() / 3;
  if (nv == 0) {
    throw MeshFormatError("contains no vertices ('v' lines)");
  }
  ObjFaces f = readFaces(text, nv, d.texcoords, d.normals.size() / 3);

  scan.vertices = nv;
  scan.faces = f.faceList.faces();
  scan.degenerateFaces = f.faceList.degenerate();
  scan.nonManifoldEdges = f.faceList.nonManifoldEdges();
  scan.unreferencedVertices = f.faceList.unreferenced(nv);
  scan.normals = f.anyNormalRef;
  scan.colors = d.coloredVertices == nv;
  scan.canonical = canonicalObj(d, f, scan.colors);
  scan.normalFilled = std::move(f.normalRef);
  if (f.faceList.faces() > 0) { // without faces OpenMesh colours every vertex
    scan.colorFilled = std::move(f.cornerRef);
  }
  addObjWarnings(d, nv, scan.warnings);
  return scan;
}

} // namespace qv
