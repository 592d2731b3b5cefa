#include "meshio/formats/OffValidator.h"

#include "mesh/FaceList.h"
#include "meshio/TextScan.h"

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

// OpenMesh tells float colours (0..1) from integer ones (0..255) by a '.'.
unsigned char colorByte(float value, bool isFloat) {
  const float scaled = isFloat ? value * 255.0f : value;
  return static_cast<unsigned char>(std::clamp(scaled, 0.0f, 255.0f));
}

} // namespace

MeshFileScan validateOff(std::string_view bytes) {
  const std::string_view text = checkedText(bytes, "OFF");
  MeshFileScan scan;
  scan.canonicalExtension = "off";
  scan.detail = "ASCII OFF";

  // Comments and blank lines carry nothing; OpenMesh stumbles over them.
  std::vector<Line> lines;
  std::vector<std::string_view> tokens;
  {
    TextLines reader(text);
    std::string_view raw;
    while (reader.next(raw)) {
      const std::size_t hash = raw.find('#');
      const std::string_view body = raw.substr(0, hash);
      if (body.find_first_not_of(" \t\r\f\v") != std::string_view::npos) {
        lines.push_back({reader.lineNumber(), body});
      }
    }
  }
  if (lines.empty()) {
    throw MeshFormatError("has no OFF header (the file holds only comments or blanks)");
  }

  // Header keyword, then V F [E], possibly on the same line.
  OffHeader header;
  splitTokens(lines[0].text, tokens);
  if (tokens[0] == "OFF" && tokens.size() > 1 && tokens[1] == "BINARY") {
    throw MeshFormatError("is a binary OFF file; quatview reads ASCII OFF only");
  }
  if (!parseKeyword(tokens[0], header)) {
    throw MeshFormatError(
        "does not start with an OFF header (first line: " + quoted(lines[0].text) + ")");
  }
  if (tokens.size() > 1 && tokens[1] == "BINARY") {
    throw MeshFormatError("is a binary OFF file; quatview reads ASCII OFF only");
  }
  std::vector<std::string_view> counts(tokens.begin() + 1, tokens.end());
  std::size_t next = 1;
  if (counts.empty()) {
    if (lines.size() < 2) {
      throw MeshFormatError("OFF header has no vertex and face counts");
    }
    splitTokens(lines[1].text, counts);
    next = 2;
  }
  if (counts.size() < 2) {
    throw MeshFormatError(
        "OFF header has no face count (counts line: " + quoted(lines[next - 1].text) + ")");
  }
  const std::size_t nv = parseCount(counts[0], "vertex");
  const std::size_t nf = parseCount(counts[1], "face");
  if (counts.size() > 2) {
    parseCount(counts[2], "edge");
  }

  // Every vertex and every face takes a line: check before reading any.
  const std::size_t room = lines.size() - next;
  if (nv > room) {
    throw MeshFormatError("header declares " + std::to_string(nv) +
                          " vertices but the file has room for at most " + std::to_string(room));
  }
  if (nf > room - nv) {
    throw MeshFormatError("header declares " + std::to_string(nf) +
                          " faces but the file has room for at most " + std::to_string(room - nv));
  }
  if (nv == 0) {
    throw MeshFormatError("contains no vertices (the header declares 0)");
  }

  // Vertices: x y z [nx ny nz] [colour] [s t].
  const std::size_t base = header.normals ? 6 : 3;
  const std::size_t tex = header.texcoords ? 2 : 0;
  std::vector<float> values;
  std::vector<unsigned char> colors;
  std::size_t colored = 0;
  std::string vertexText;
  for (std::size_t i = 0; i < nv; ++i) {
    const Line& l = lines[next + i];
    const std::string record =
        "vertex " + std::to_string(i) + " (line " + std::to_string(l.number) + ")";
    splitTokens(l.text, tokens);
    values.clear();
    for (std::string_view t : tokens) {
      float f = 0.0f;
      const NumberStatus st = parseFloat(t, f);
      if (st != NumberStatus::Ok) {
        const char* what = values.size() < 3      ? "coordinate"
                           : values.size() < base ? "normal"
                                                  : "value";
        throw MeshFormatError(record + " has " + numberProblem(st, t, what));
      }
      values.push_back(f);
    }
    if (values.size() < base) {
      throw MeshFormatError(record + " has " + counted(values.size(), "value", "values") +
                            "; this OFF variant needs at least " + std::to_string(base));
    }
    for (std::size_t c = 0; c < base; ++c) {
      appendNumber(vertexText, values[c]);
      vertexText += ' ';
    }
    vertexText.back() = '\n';
    const std::size_t extra = values.size() - base;
    if (header.colors && extra >= tex + 3 && extra <= tex + 4) {
      const std::string_view first = tokens[base];
      const bool isFloat = first.find_first_of(".eE") != std::string_view::npos;
      for (std::size_t c = 0; c < 3; ++c) {
        colors.push_back(colorByte(values[base + c], isFloat));
      }
      ++colored;
    } else {
      colors.insert(colors.end(), 3, 0);
    }
  }

  // Faces: n i0 .. i(n-1) [colour], which is dropped.
  FaceList faceList;
  std::vector<std::uint32_t> face;
  std::string faceText;
  for (std::size_t i = 0; i < nf; ++i) {
    const Line& l = lines[next + nv + i];
    const std::string record =
        "face " + std::to_string(i) + " (line " + std::to_string(l.number) + ")";
    splitTokens(l.text, tokens);
    long long n = 0;
    if (!parseInteger(tokens[0], n) || n < 0) {
      throw MeshFormatError(record + " has an invalid vertex count " + quoted(tokens[0]));
    }
    if (static_cast<unsigned long long>(n) > tokens.size() - 1) {
      throw MeshFormatError(record + " says it has " + std::to_string(n) + " vertices but lists " +
                            std::to_string(tokens.size() - 1));
    }
    face.clear();
    appendNumber(faceText, n);
    for (std::size_t j = 1; j <= static_cast<std::size_t>(n); ++j) {
      long long v = 0;
      if (!parseInteger(tokens[j], v)) {
        throw MeshFormatError(record + " has an invalid vertex index " + quoted(tokens[j]));
      }
      if (v < 0 || static_cast<unsigned long long>(v) >= nv) {
        throw MeshFormatError(record + " refers to vertex " + std::to_string(v) +
                              " but there are " + counted(nv, "vertex", "vertices"));
      }
      face.push_back(static_cast<std::uint32_t>(v));
      faceText += ' ';
      appendNumber(faceText, v);
    }
    faceText += '\n';
    faceList.add(face, FaceList::Repeats::Drop);
  }

  scan.vertices = nv;
  scan.faces = faceList.faces();
  scan.degenerateFaces = faceList.degenerate();
  scan.nonManifoldEdges = faceList.nonManifoldEdges();
  scan.unreferencedVertices = faceList.unreferenced(nv);
  scan.normals = header.normals;
  scan.colors = header.colors && colored == nv;
  if (header.colors && colored < nv) {
    scan.warnings.push_back("vertex colours ignored: only " + std::to_string(colored) + " of " +
                            std::to_string(nv) + " vertices have RGB values");
  }

  std::string& out = scan.canonical;
  out = std::string(scan.colors ? "C" : "") + (scan.normals ? "N" : "") + "OFF\n";
  out += std::to_string(nv) + " " + std::to_string(nf) + " 0\n";
  if (scan.colors) {
    // Colours go after the coordinates (and normals) of each vertex line.
    TextLines vlines(vertexText);
    std::string_view vl;
    std::size_t i = 0;
    while (vlines.next(vl)) {
      out += vl;
      for (int c = 0; c < 3; ++c) {
        out += ' ';
        appendNumber(out, static_cast<long long>(colors[3 * i + static_cast<std::size_t>(c)]));
      }
      out += '\n';
      ++i;
    }
  } else {
    out += vertexText;
  }
  out += faceText;
  return scan;
}

} // namespace qv
