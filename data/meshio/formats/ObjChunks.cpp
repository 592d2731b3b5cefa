// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/ObjChunks.h"

#include "compute/Parallel.h"
#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/TextScan.h"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <cstring>

namespace qv {
namespace {

// What one chunk of lines held. References are kept as the file wrote them
// when positive (1-based, absolute); a negative (relative) one is resolved
// against the chunk's own count so far and settled once the counts of the
// chunks before it are known.
struct RelativeRef {
  std::size_t corner;  // position in `corners`
  long long localBase; // 1-based index it denotes counting only this chunk's records
};

struct Chunk {
  bool common = true; // false: leave the file to the line-by-line reader
  std::vector<float> positions, normals;
  std::vector<unsigned char> colors;
  std::size_t vertices = 0, normalCount = 0, texcoords = 0, colored = 0;
  std::vector<std::int32_t> corners;    // v references, 0 where relative
  bool normalRefsUsed = false;          // some corner references a normal
  std::vector<std::int32_t> normalRefs; // vn references per corner (0: none), once used
  bool polygons = false;                // some face is not a triangle
  std::vector<std::uint32_t> faceEnds;  // corner end of each face, once `polygons`
  std::size_t faces = 0;
  std::vector<RelativeRef> relV, relN;
  long long maxV = 0, maxN = 0, maxT = 0;
  long long minRelT = LLONG_MAX; // smallest local index a relative vt reference denotes
};

bool isBlank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// The next blank-separated token of [p, end), as splitTokens splits: a '#'
// ends the line, also inside a token.
bool nextToken(const char*& p, const char* end, std::string_view& token) {
  while (p < end && isBlank(*p)) {
    ++p;
  }
  if (p >= end || *p == '#') {
    p = end;
    return false;
  }
  const char* start = p;
  while (p < end && !isBlank(*p) && *p != '#') {
    ++p;
  }
  token = std::string_view(start, static_cast<std::size_t>(p - start));
  return true;
}

// Up to `maxCount` reals after the keyword, as the line-by-line reader takes
// them (later tokens unread); -1 when one is not a valid float.
int readReals(const char*& p, const char* end, float* out, int maxCount) {
  int n = 0;
  std::string_view token;
  while (n < maxCount && nextToken(p, end, token)) {
    if (parseFloat(token, out[n]) != NumberStatus::Ok) {
      return -1;
    }
    ++n;
  }
  return n;
}

// A reference the chunks take: also no index 0 (OBJ has none; a 0 texture
// or normal the line-by-line reader reads as absent) and none beyond 32 bits.
bool readReference(std::string_view token, long long ref[3]) {
  if (!splitObjReference(token, ref)) {
    return false;
  }
  for (long long r : {ref[0], ref[1], ref[2]}) {
    if (r > INT32_MAX || r < -static_cast<long long>(INT32_MAX)) {
      return false;
    }
  }
  return ref[0] != 0;
}

void readFace(const char*& p, const char* end, Chunk& c) {
  std::string_view token;
  std::size_t n = 0;
  while (nextToken(p, end, token)) {
    long long ref[3];
    if (!readReference(token, ref)) {
      c.common = false;
      return;
    }
    const std::size_t corner = c.corners.size();
    if (ref[0] > 0) {
      c.maxV = std::max(c.maxV, ref[0]);
      c.corners.push_back(static_cast<std::int32_t>(ref[0]));
    } else {
      c.relV.push_back({corner, static_cast<long long>(c.vertices) + ref[0] + 1});
      c.corners.push_back(0);
    }
    if (ref[1] > 0) {
      c.maxT = std::max(c.maxT, ref[1]);
    } else if (ref[1] < 0) {
      c.minRelT = std::min(c.minRelT, static_cast<long long>(c.texcoords) + ref[1] + 1);
    }
    if (ref[2] != 0 && !c.normalRefsUsed) {
      c.normalRefsUsed = true;
      c.normalRefs.assign(corner, 0); // the corners before had none
    }
    if (c.normalRefsUsed) {
      if (ref[2] > 0) {
        c.maxN = std::max(c.maxN, ref[2]);
        c.normalRefs.push_back(static_cast<std::int32_t>(ref[2]));
      } else {
        if (ref[2] < 0) {
          c.relN.push_back({corner, static_cast<long long>(c.normalCount) + ref[2] + 1});
        }
        c.normalRefs.push_back(0);
      }
    }
    ++n;
  }
  if (n < 3) { // the line-by-line reader counts it as degenerate
    c.common = false;
    return;
  }
  if (n != 3 && !c.polygons) {
    c.polygons = true;
    c.faceEnds.reserve(c.faces + 2);
    for (std::size_t f = 1; f <= c.faces; ++f) {
      c.faceEnds.push_back(static_cast<std::uint32_t>(3 * f));
    }
  }
  ++c.faces;
  if (c.polygons) {
    if (c.corners.size() > UINT32_MAX) {
      c.common = false;
      return;
    }
    c.faceEnds.push_back(static_cast<std::uint32_t>(c.corners.size()));
  }
}

void readVertex(const char*& p, const char* end, Chunk& c) {
  float v[7];
  const int n = readReals(p, end, v, 7);
  if (n < 3) {
    c.common = false;
    return;
  }
  c.positions.insert(c.positions.end(), v, v + 3);
  if (n == 6) {
    ++c.colored;
    for (int k = 3; k < 6; ++k) { // OpenMesh's color_cast of the clamped value
      c.colors.push_back(static_cast<unsigned char>(std::clamp(v[k], 0.0f, 1.0f) * 255.0f + 0.5f));
    }
  } else {
    c.colors.insert(c.colors.end(), 3, 0);
  }
  ++c.vertices;
}

Chunk readChunk(std::string_view text) {
  Chunk c;
  // A rough reserve from the chunk's size (a vertex line of a float mesh is
  // about 30 bytes, a face line about 20): one growth at most, not twenty.
  c.positions.reserve(text.size() / 40);
  c.corners.reserve(text.size() / 12);
  const char* p = text.data();
  const char* const stop = p + text.size();
  while (p < stop && c.common) {
    const char* nl =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(stop - p)));
    const char* lineEnd = nl ? nl : stop;
    const char* next = nl ? nl + 1 : stop;
    if (lineEnd > p && lineEnd[-1] == '\r') {
      --lineEnd;
    }
    if (lineEnd > p && lineEnd[-1] == '\\') { // a continuation: the reader refuses it
      c.common = false;
      break;
    }
    std::string_view k;
    const char* q = p;
    if (nextToken(q, lineEnd, k)) {
      if (k == "v") {
        readVertex(q, lineEnd, c);
      } else if (k == "f" || k == "fo") {
        readFace(q, lineEnd, c);
      } else if (k == "vn") {
        float v[3];
        if (readReals(q, lineEnd, v, 3) != 3) {
          c.common = false;
        } else {
          c.normals.insert(c.normals.end(), v, v + 3);
          ++c.normalCount;
        }
      } else if (k == "vt") {
        float v[3];
        if (readReals(q, lineEnd, v, 3) < 0) {
          c.common = false;
        }
        ++c.texcoords;
      } else if (!isIgnorableObjStatement(k)) {
        c.common = false; // elements and unknown statements: the reader warns
      }
    }
    p = next;
  }
  return c;
}

// Splits `text` into `n` runs of whole lines.
std::vector<std::string_view> lineChunks(std::string_view text, int n) {
  std::vector<std::string_view> out;
  std::size_t begin = 0;
  for (int i = 1; i <= n && begin < text.size(); ++i) {
    std::size_t end = text.size() * static_cast<std::size_t>(i) / static_cast<std::size_t>(n);
    if (i < n) {
      end = std::max(end, begin);
      const std::size_t nl = text.find('\n', end);
      end = nl == std::string_view::npos ? text.size() : nl + 1;
    } else {
      end = text.size();
    }
    out.push_back(text.substr(begin, end - begin));
    begin = end;
  }
  return out;
}

int threadsFor(std::size_t bytes, int threads) {
  // The computed fields' rule over lines (an OBJ line is about 50 bytes at
  // most for a float mesh): one thread below 2 MB, then up to 8 cores.
  constexpr std::size_t kBytesPerLine = 50;
  return threads > 0 ? threads : compute::defaultThreadCount(bytes / kBytesPerLine);
}

template <typename T> void appendAll(std::vector<T>& out, const std::vector<T>& in) {
  out.insert(out.end(), in.begin(), in.end());
}

} // namespace

bool isIgnorableObjStatement(std::string_view k) {
  static constexpr std::array<std::string_view, 14> kKnown = {
      "o",   "g",      "s",      "mtllib", "usemtl", "vp",         "cstype",
      "deg", "maplib", "usemap", "mg",     "lod",    "shadow_obj", "trace_obj"};
  return std::find(kKnown.begin(), kKnown.end(), k) != kKnown.end();
}

bool splitObjReference(std::string_view token, long long ref[3]) {
  std::array<std::string_view, 3> parts{};
  std::size_t part = 0, start = 0;
  for (std::size_t i = 0; i <= token.size(); ++i) {
    if (i == token.size() || token[i] == '/') {
      if (part >= 3) {
        return false;
      }
      parts[part++] = token.substr(start, i - start);
      start = i + 1;
    }
  }
  ref[0] = ref[1] = ref[2] = 0;
  if (parts[0].empty() || !parseInteger(parts[0], ref[0])) {
    return false;
  }
  for (std::size_t i = 1; i < part; ++i) {
    if (!parts[i].empty() && !parseInteger(parts[i], ref[i])) {
      return false;
    }
  }
  return true;
}

std::optional<MeshFileScan> parseObjChunks(std::string_view text, int threads) {
  const std::vector<std::string_view> parts = lineChunks(text, threadsFor(text.size(), threads));
  std::vector<Chunk> chunks(parts.size());
  compute::parallelFor(parts.size(), static_cast<int>(parts.size()), [&](compute::Range r, int) {
    for (std::size_t i = r.begin; i < r.end; ++i) {
      chunks[i] = readChunk(parts[i]);
    }
  });
  // Totals, and each chunk's first record numbers (for relative references).
  std::size_t nv = 0, nn = 0, nt = 0, colored = 0, faces = 0, corners = 0;
  bool polygons = false, normalRefs = false;
  std::vector<std::size_t> baseV, baseN, baseCorner;
  for (const Chunk& c : chunks) {
    if (!c.common) {
      return std::nullopt;
    }
    if (c.minRelT != LLONG_MAX && static_cast<long long>(nt) + c.minRelT < 1) {
      return std::nullopt; // a relative vt before the first
    }
    baseV.push_back(nv);
    baseN.push_back(nn);
    baseCorner.push_back(corners);
    nv += c.vertices;
    nn += c.normalCount;
    nt += c.texcoords;
    colored += c.colored;
    faces += c.faces;
    corners += c.corners.size();
    polygons = polygons || c.polygons;
    normalRefs = normalRefs || c.normalRefsUsed;
  }
  if (nv == 0 || nv > static_cast<std::size_t>(INT32_MAX) || (colored != 0 && colored != nv) ||
      corners > UINT32_MAX) {
    return std::nullopt; // no vertices, too many, some coloured: the reader says so
  }
  for (const Chunk& c : chunks) {
    if (c.maxV > static_cast<long long>(nv) || c.maxN > static_cast<long long>(nn) ||
        c.maxT > static_cast<long long>(nt)) {
      return std::nullopt;
    }
  }

  MeshFileScan scan;
  scan.canonicalExtension = "ply"; // what OpenMesh reads if the direct build refuses
  scan.detail = "OBJ";
  MeshArrays& a = scan.arrays;
  a.points.reserve(3 * nv);
  for (const Chunk& c : chunks) {
    appendAll(a.points, c.positions);
  }
  if (colored == nv) {
    a.colors.reserve(3 * nv);
    for (const Chunk& c : chunks) {
      appendAll(a.colors, c.colors);
    }
  }
  // Corners 0-based; relative ones resolved with the counts before them.
  a.faceIndices.resize(corners);
  std::vector<char> inRange(chunks.size(), 1);
  compute::parallelFor(chunks.size(), static_cast<int>(chunks.size()), [&](compute::Range r, int) {
    for (std::size_t i = r.begin; i < r.end; ++i) {
      const Chunk& c = chunks[i];
      std::uint32_t* out = a.faceIndices.data() + baseCorner[i];
      for (std::size_t k = 0; k < c.corners.size(); ++k) {
        out[k] = static_cast<std::uint32_t>(c.corners[k] - 1);
      }
      for (const RelativeRef& rel : c.relV) {
        const long long v = static_cast<long long>(baseV[i]) + rel.localBase;
        if (v < 1) {
          inRange[i] = 0;
          continue;
        }
        out[rel.corner] = static_cast<std::uint32_t>(v - 1);
      }
    }
  });
  if (std::find(inRange.begin(), inRange.end(), 0) != inRange.end()) {
    return std::nullopt;
  }
  if (polygons) {
    a.faceOffsets.reserve(faces + 1);
    a.faceOffsets.push_back(0);
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      const Chunk& c = chunks[i];
      for (std::size_t f = 0; f < c.faces; ++f) {
        const std::size_t end = c.polygons ? c.faceEnds[f] : 3 * (f + 1);
        a.faceOffsets.push_back(baseCorner[i] + end);
      }
    }
  }
  scan.vertices = nv;
  countArrayFaces(scan, 0);
  if (scan.degenerateFaces > 0) {
    return std::nullopt; // a face lists a vertex twice: the reader removes it and says so
  }
  // Normals through the corners, in file order: the last corner of a vertex wins.
  std::vector<bool> normalFilled;
  if (normalRefs) {
    a.normals.assign(3 * nv, 0.0f);
    normalFilled.assign(nv, false);
    std::vector<float> vn;
    vn.reserve(3 * nn);
    for (const Chunk& c : chunks) {
      appendAll(vn, c.normals);
    }
    for (std::size_t i = 0; i < chunks.size(); ++i) {
      const Chunk& c = chunks[i];
      if (!c.normalRefsUsed) {
        continue;
      }
      std::vector<std::int32_t> refs = c.normalRefs;
      for (const RelativeRef& rel : c.relN) {
        const long long n = static_cast<long long>(baseN[i]) + rel.localBase;
        if (n < 1) {
          return std::nullopt;
        }
        refs[rel.corner] = static_cast<std::int32_t>(n);
      }
      const std::uint32_t* v = a.faceIndices.data() + baseCorner[i];
      for (std::size_t k = 0; k < refs.size(); ++k) {
        if (refs[k] != 0) {
          std::memcpy(&a.normals[3 * std::size_t{v[k]}], &vn[3 * std::size_t(refs[k] - 1)], 12);
          normalFilled[v[k]] = true;
        }
      }
    }
  }
  chunks.clear();

  scan.normals = normalRefs;
  scan.colors = colored == nv;
  scan.normalFilled = std::move(normalFilled);
  if (scan.colors && faces > 0) { // OpenMesh colours only the vertices faces use
    scan.colorFilled.assign(nv, false);
    for (const std::uint32_t v : a.faceIndices) {
      scan.colorFilled[v] = true;
    }
  }
  return scan;
}

} // namespace qv
