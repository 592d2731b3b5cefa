// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/OffParser.h"

#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/TextScan.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace qv {
namespace {

struct Line {
  std::size_t number;
  std::string_view text;
};

struct OffHeader {
  bool texcoords = false; // ST
  bool colors = false;    // C
  bool normals = false;   // N
};

// Parses "[ST][C][N][4][n]OFF [BINARY]".
bool parseKeyword(std::string_view k, OffHeader& h) {
  if (k.size() < 3 || k.substr(k.size() - 3) != "OFF") {
    return false;
  }
  std::string_view p = k.substr(0, k.size() - 3);
  if (p.substr(0, 2) == "ST") {
    h.texcoords = true;
    p.remove_prefix(2);
  }
  if (!p.empty() && p[0] == 'C') {
    h.colors = true;
    p.remove_prefix(1);
  }
  if (!p.empty() && p[0] == 'N') {
    h.normals = true;
    p.remove_prefix(1);
  }
  if (!p.empty() && (p[0] == '4' || p[0] == 'n')) {
    throw MeshFormatError("header " + quoted(k) +
                          " declares vertices that are not 3D (4OFF/nOFF); quatview reads 3D OFF");
  }
  return p.empty();
}

std::size_t parseCount(std::string_view token, const char* what) {
  long long n = 0;
  if (!parseInteger(token, n)) {
    throw MeshFormatError(std::string("header has an invalid ") + what + " count " + quoted(token));
  }
  if (n < 0) {
    throw MeshFormatError(std::string("header has a negative ") + what + " count (" +
                          std::to_string(n) + ")");
  }
  return static_cast<std::size_t>(n);
}

// OpenMesh tells float colours (0..1) from integer ones (0..255) by a '.',
// and rounds float ones to the nearest byte (its color_cast).
unsigned char colorByte(float value, bool isFloat) {
  const float scaled = isFloat ? value * 255.0f + 0.5f : value;
  return static_cast<unsigned char>(std::clamp(scaled, 0.0f, 255.0f));
}

// Comments and blank lines carry nothing; OpenMesh stumbles over them.
std::vector<Line> contentLines(std::string_view text) {
  std::vector<Line> lines;
  TextLines reader(text);
  std::string_view raw;
  while (reader.next(raw)) {
    const std::size_t hash = raw.find('#');
    const std::string_view body = raw.substr(0, hash);
    if (body.find_first_not_of(" \t\r\f\v") != std::string_view::npos) {
      lines.push_back({reader.lineNumber(), body});
    }
  }
  if (lines.empty()) {
    throw MeshFormatError("has no OFF header (the file holds only comments or blanks)");
  }
  return lines;
}

struct OffCounts {
  OffHeader header;
  std::size_t nv = 0, nf = 0;
  std::size_t next = 1; // the first vertex line
};

// Header keyword, then V F [E], possibly on the same line; the counts are
// checked against the lines there are before anything is read.
OffCounts readHeader(const std::vector<Line>& lines) {
  OffCounts h;
  std::vector<std::string_view> tokens;
  splitTokens(lines[0].text, tokens);
  if (tokens[0] == "OFF" && tokens.size() > 1 && tokens[1] == "BINARY") {
    throw MeshFormatError("is a binary OFF file; quatview reads ASCII OFF only");
  }
  if (!parseKeyword(tokens[0], h.header)) {
    throw MeshFormatError(
        "does not start with an OFF header (first line: " + quoted(lines[0].text) + ")");
  }
  if (tokens.size() > 1 && tokens[1] == "BINARY") {
    throw MeshFormatError("is a binary OFF file; quatview reads ASCII OFF only");
  }
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  if (counts.empty()) {
    if (lines.size() < 2) {
      throw MeshFormatError("OFF header has no vertex and face counts");
    }
    splitTokens(lines[1].text, counts);
    h.next = 2;
  }
  if (counts.size() < 2) {
    throw MeshFormatError(
        "OFF header has no face count (counts line: " + quoted(lines[h.next - 1].text) + ")");
  }
  h.nv = parseCount(counts[0], "vertex");
  h.nf = parseCount(counts[1], "face");
  if (counts.size() > 2) {
    parseCount(counts[2], "edge");
  }
  // Every vertex and every face takes a line.
  const std::size_t room = lines.size() - h.next;
  if (h.nv > room) {
    throw MeshFormatError("header declares " + std::to_string(h.nv) +
                          " vertices but the file has room for at most " + std::to_string(room));
  }
  if (h.nf > room - h.nv) {
    throw MeshFormatError("header declares " + std::to_string(h.nf) +
                          " faces but the file has room for at most " +
                          std::to_string(room - h.nv));
  }
  if (h.nv == 0) {
    throw MeshFormatError("contains no vertices (the header declares 0)");
  }
  return h;
}

struct OffVertices {
  std::vector<float> points, normals; // x y z [nx ny nz] per vertex
  std::vector<unsigned char> colors;
  std::size_t colored = 0;
};

// Vertices: x y z [nx ny nz] [colour] [s t].
OffVertices readVertices(const std::vector<Line>& lines, const OffCounts& h) {
  OffVertices out;
  const std::size_t base = h.header.normals ? 6 : 3;
  const std::size_t tex = h.header.texcoords ? 2 : 0;
  std::vector<float> values;
  std::vector<std::string_view> tokens;
  out.points.reserve(3 * h.nv);
  if (h.header.normals) {
    out.normals.reserve(3 * h.nv);
  }
  for (std::size_t i = 0; i < h.nv; ++i) {
    const Line& l = lines[h.next + i];
    // Made only for a message: two numbers turned to text on every line
    // were a good part of reading a big file.
    const auto record = [&] {
      return "vertex " + std::to_string(i) + " (line " + std::to_string(l.number) + ")";
    };
    splitTokens(l.text, tokens);
    values.clear();
    for (std::string_view t : tokens) {
      float f = 0.0f;
      const NumberStatus st = parseFloat(t, f);
      if (st != NumberStatus::Ok) {
        const char* what = values.size() < 3      ? "coordinate"
                           : values.size() < base ? "normal"
                                                  : "value";
        throw MeshFormatError(record() + " has " + numberProblem(st, t, what));
      }
      values.push_back(f);
    }
    if (values.size() < base) {
      throw MeshFormatError(record() + " has " + counted(values.size(), "value", "values") +
                            "; this OFF variant needs at least " + std::to_string(base));
    }
    out.points.insert(out.points.end(), values.begin(), values.begin() + 3);
    if (h.header.normals) {
      out.normals.insert(out.normals.end(), values.begin() + 3, values.begin() + 6);
    }
    const std::size_t extra = values.size() - base;
    if (h.header.colors && extra >= tex + 3 && extra <= tex + 4) {
      const std::string_view first = tokens[base];
      const bool isFloat = first.find_first_of(".eE") != std::string_view::npos;
      for (std::size_t c = 0; c < 3; ++c) {
        out.colors.push_back(colorByte(values[base + c], isFloat));
      }
      ++out.colored;
    } else {
      out.colors.insert(out.colors.end(), 3, 0);
    }
  }
  return out;
}

// Faces: n i0 .. i(n-1) [colour], which is dropped, into `arrays`; a face
// of fewer than 3 corners is counted in `shortFaces` (every reader drops it).
void readFaces(const std::vector<Line>& lines, const OffCounts& h, MeshArrays& arrays,
               std::size_t& shortFaces) {
  std::vector<std::uint32_t> face;
  std::vector<std::string_view> tokens;
  arrays.faceIndices.reserve(3 * h.nf);
  for (std::size_t i = 0; i < h.nf; ++i) {
    const Line& l = lines[h.next + h.nv + i];
    const auto record = [&] {
      return "face " + std::to_string(i) + " (line " + std::to_string(l.number) + ")";
    };
    splitTokens(l.text, tokens);
    long long n = 0;
    if (!parseInteger(tokens[0], n) || n < 0) {
      throw MeshFormatError(record() + " has an invalid vertex count " + quoted(tokens[0]));
    }
    if (static_cast<unsigned long long>(n) > tokens.size() - 1) {
      throw MeshFormatError(record() + " says it has " + std::to_string(n) +
                            " vertices but lists " + std::to_string(tokens.size() - 1));
    }
    face.clear();
    for (std::size_t j = 1; j <= static_cast<std::size_t>(n); ++j) {
      long long v = 0;
      if (!parseInteger(tokens[j], v)) {
        throw MeshFormatError(record() + " has an invalid vertex index " + quoted(tokens[j]));
      }
      if (v < 0 || static_cast<unsigned long long>(v) >= h.nv) {
        throw MeshFormatError(record() + " refers to vertex " + std::to_string(v) +
                              " but there are " + counted(h.nv, "vertex", "vertices"));
      }
      face.push_back(static_cast<std::uint32_t>(v));
    }
    if (face.size() < 3) {
      ++shortFaces;
      continue;
    }
    arrays.addFace(face.data(), face.size());
  }
}

} // namespace

MeshFileScan parseOff(std::string_view bytes) {
  const std::string_view text = checkedText(bytes, "OFF");
  MeshFileScan scan;
  // Parsed once into arrays, as PLY is: a triangle OFF goes to the direct
  // build and is drawn before it; anything else reaches OpenMesh as the
  // arrays' PLY copy (the same importer, the same dropped faces).
  scan.canonicalExtension = "ply";
  scan.detail = "ASCII OFF";
  const std::vector<Line> lines = contentLines(text);
  const OffCounts h = readHeader(lines);
  OffVertices vertices = readVertices(lines, h);
  std::size_t shortFaces = 0;
  readFaces(lines, h, scan.arrays, shortFaces);

  scan.vertices = h.nv;
  scan.normals = h.header.normals;
  scan.colors = h.header.colors && vertices.colored == h.nv;
  if (h.header.colors && vertices.colored < h.nv) {
    scan.warnings.push_back("vertex colours ignored: only " + std::to_string(vertices.colored) +
                            " of " + std::to_string(h.nv) + " vertices have RGB values");
  }
  scan.arrays.points = std::move(vertices.points);
  scan.arrays.normals = std::move(vertices.normals);
  if (scan.colors) {
    scan.arrays.colors = std::move(vertices.colors);
  }
  countArrayFaces(scan, shortFaces);
  return scan;
}

} // namespace qv
