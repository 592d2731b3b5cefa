// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/StlParser.h"

#include "fileio/FileNames.h"
#include "mesh/PointIds.h"
#include "meshio/formats/ArrayFaceCounts.h"
#include "meshio/formats/LittleEndian.h"
#include "meshio/formats/TextScan.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <unordered_map>

namespace qv {
namespace {

constexpr std::size_t kHeader = 84;
constexpr std::size_t kTriangle = 50;

std::string floatText(float f) {
  if (std::isnan(f)) {
    return "nan";
  }
  return f > 0 ? "inf" : "-inf";
}

// Merges corners by exact position (-0 == +0) as triangles arrive, so no
// list of every corner is held.
class StlMerger {
public:
  // A closed triangle mesh has about half as many vertices as triangles, an
  // open one a few more (its boundary): the table and the points are sized
  // for that (a soup of separate triangles grows them).
  explicit StlMerger(std::size_t expectedTriangles) : ids_(expectedTriangles / 2 + 16) {
    scan_.arrays.faceIndices.reserve(3 * expectedTriangles);
    scan_.arrays.points.reserve(3 * (expectedTriangles / 2 + expectedTriangles / 32 + 16));
  }

  // A corner's key: its coordinates' bits, with one zero (-0 == +0) as
  // OpenMesh's comparison has.
  static void keyOf(const float corner[3], std::uint32_t key[3]) {
    for (int a = 0; a < 3; ++a) {
      float f = corner[a];
      if (f == 0.0f) {
        f = 0.0f;
      }
      std::memcpy(&key[a], &f, 4);
    }
  }

  // Warms the table for a triangle still to come (binary STL: a few ahead).
  void prefetch(const float corners[9]) const {
    for (int c = 0; c < 3; ++c) {
      std::uint32_t key[3];
      keyOf(corners + 3 * c, key);
      ids_.prefetch(key);
    }
  }

  void addTriangle(const float corners[9]) {
    face_.clear();
    for (int c = 0; c < 3; ++c) {
      std::uint32_t key[3];
      keyOf(corners + 3 * c, key);
      const std::uint32_t id = ids_.id(key);
      std::vector<float>& points = scan_.arrays.points;
      if (id == points.size() / 3) { // first seen
        float p[3];
        std::memcpy(p, key, 12);
        points.insert(points.end(), p, p + 3);
      }
      face_.push_back(id);
    }
    scan_.arrays.addFace(face_.data(), 3);
  }

  MeshFileScan finish(std::string detail) {
    if (scan_.arrays.faceCount() == 0) {
      throw MeshFormatError("contains no triangles");
    }
    scan_.canonicalExtension = "stl";
    scan_.detail = std::move(detail);
    scan_.vertices = ids_.size();
    countArrayFaces(scan_, 0);
    return std::move(scan_);
  }

private:
  MeshFileScan scan_;
  PointIds ids_;
  std::vector<std::uint32_t> face_;
};

// The 9 corner coordinates of binary triangle record `rec`.
void loadCorners(const char* rec, float corners[9]) {
  for (int i = 0; i < 9; ++i) {
    const std::uint32_t bits = loadLE32(rec + 12 + 4 * i);
    std::memcpy(&corners[i], &bits, 4);
  }
}

// Merges `count` binary records from `records`, the first being triangle
// `first` of the file.
void mergeRecords(StlMerger& merger, const char* records, std::size_t count, std::size_t first) {
  // How many triangles ahead the merge warms the table: about as many
  // lookups in flight as a core keeps misses outstanding.
  constexpr std::size_t kAhead = 4;
  float corners[9];
  for (std::size_t t = 0; t < count; ++t) {
    if (t + kAhead < count) {
      float ahead[9];
      loadCorners(records + kTriangle * (t + kAhead), ahead);
      merger.prefetch(ahead); // (a non-finite one is refused when its turn comes)
    }
    loadCorners(records + kTriangle * t, corners);
    for (int i = 0; i < 9; ++i) {
      if (!std::isfinite(corners[i])) {
        throw MeshFormatError("triangle " + std::to_string(first + t) +
                              " has a non-finite coordinate (" + floatText(corners[i]) + ")");
      }
    }
    merger.addTriangle(corners);
  }
}

// Reads ASCII STL tokens line by line, keeping line numbers for messages.
struct TokenStream {
  explicit TokenStream(std::string_view text) : lines(text) {}
  bool next(std::string_view& token) {
    while (index >= tokens.size()) {
      std::string_view line;
      if (!lines.next(line)) {
        return false;
      }
      splitTokens(line, tokens, 0);
      index = 0;
    }
    token = tokens[index++];
    return true;
  }
  void skipLine() { index = tokens.size(); }
  std::size_t line() const { return lines.lineNumber(); }
  TextLines lines;
  std::vector<std::string_view> tokens;
  std::size_t index = 0;
};

MeshFileScan asciiStl(std::string_view text) {
  TokenStream in(text);
  StlMerger merger(text.size() / 256); // an ASCII facet takes about 250 bytes
  float corners[9];
  std::vector<std::string> warnings;
  std::string_view tok;
  auto where = [&] {
    return "line " + std::to_string(in.line());
  };
  auto expect = [&](const char* word, const std::string& context) {
    if (!in.next(tok)) {
      throw MeshFormatError("ASCII STL ends inside " + context);
    }
    if (lowerAscii(tok) != word) {
      throw MeshFormatError("ASCII STL " + where() + ": expected '" + word + "' in " + context +
                            ", found " + quoted(tok));
    }
  };
  bool inSolid = false;
  std::size_t facet = 0;
  while (in.next(tok)) {
    const std::string k = lowerAscii(tok);
    if (!inSolid) {
      if (k != "solid") {
        throw MeshFormatError("ASCII STL " + where() + ": expected 'solid', found " + quoted(tok));
      }
      in.skipLine(); // the solid's name
      inSolid = true;
      continue;
    }
    if (k == "endsolid") {
      in.skipLine();
      inSolid = false;
      continue;
    }
    if (k != "facet") {
      throw MeshFormatError("ASCII STL " + where() + ": expected 'facet' or 'endsolid', found " +
                            quoted(tok));
    }
    const std::string context = "facet " + std::to_string(facet) + " (" + where() + ")";
    expect("normal", context);
    for (int i = 0; i < 3; ++i) {
      if (!in.next(tok)) {
        throw MeshFormatError("ASCII STL ends inside " + context);
      }
    }
    expect("outer", context);
    expect("loop", context);
    std::size_t corner = 0;
    for (;;) {
      if (!in.next(tok)) {
        throw MeshFormatError("ASCII STL ends inside " + context);
      }
      const std::string w = lowerAscii(tok);
      if (w == "endloop") {
        break;
      }
      if (w != "vertex") {
        throw MeshFormatError("ASCII STL " + where() + ": expected 'vertex' or 'endloop' in " +
                              context + ", found " + quoted(tok));
      }
      for (int a = 0; a < 3; ++a) {
        if (!in.next(tok)) {
          throw MeshFormatError("ASCII STL ends inside " + context);
        }
        float f = 0.0f;
        const NumberStatus st = parseFloat(tok, f);
        if (st != NumberStatus::Ok) {
          throw MeshFormatError(context + " has " + numberProblem(st, tok, "coordinate"));
        }
        if (corner < 3) {
          corners[3 * corner + static_cast<std::size_t>(a)] = f;
        }
      }
      ++corner;
    }
    if (corner != 3) {
      throw MeshFormatError(context + " has " + counted(corner, "vertex", "vertices") +
                            "; STL facets are triangles");
    }
    expect("endfacet", context);
    merger.addTriangle(corners);
    ++facet;
  }
  MeshFileScan scan = merger.finish("ASCII STL");
  if (inSolid) {
    scan.warnings.push_back("ASCII STL has no closing 'endsolid'");
  }
  return scan;
}

bool startsWithSolid(std::string_view bytes) {
  const std::size_t b = bytes.find_first_not_of(" \t\r\n");
  return b != std::string_view::npos && lowerAscii(bytes.substr(b, 5)) == "solid";
}

} // namespace

class BinaryStlStream::Merger : public StlMerger {
public:
  using StlMerger::StlMerger;
};

BinaryStlStream::BinaryStlStream(std::size_t triangles)
    : merger_(std::make_unique<Merger>(triangles)), triangles_(triangles) {}

BinaryStlStream::~BinaryStlStream() = default;

void BinaryStlStream::add(std::string_view records) {
  const std::size_t count = records.size() / kTriangle;
  if (records.size() % kTriangle != 0 || count > triangles_ - seen_) {
    throw MeshFormatError("binary STL records do not match the header's " +
                          std::to_string(triangles_) + " triangles");
  }
  mergeRecords(*merger_, records.data(), count, seen_);
  seen_ += count;
}

MeshFileScan BinaryStlStream::finish() {
  if (seen_ != triangles_) {
    throw MeshFormatError("binary STL ends after " + std::to_string(seen_) + " of the header's " +
                          std::to_string(triangles_) + " triangles");
  }
  return merger_->finish("binary STL");
}

std::optional<std::size_t> binaryStlTriangles(std::string_view header, std::uint64_t fileSize) {
  if (header.size() < kHeader) {
    return std::nullopt;
  }
  const std::uint64_t declared = loadLE32(header.data() + 80);
  if (kHeader + kTriangle * declared != fileSize) {
    return std::nullopt;
  }
  return static_cast<std::size_t>(declared);
}

MeshFileScan parseStl(std::string_view bytes) {
  if (const std::optional<std::size_t> triangles = binaryStlTriangles(bytes, bytes.size())) {
    BinaryStlStream stream(*triangles);
    stream.add(bytes.substr(kHeader));
    return stream.finish();
  }
  if (bytes.size() >= kHeader) {
    const std::uint64_t declared = loadLE32(bytes.data() + 80);
    const std::uint64_t expected = kHeader + kTriangle * declared;
    const std::string binaryView = "as a binary STL its header declares " +
                                   std::to_string(declared) + " triangles (" +
                                   std::to_string(expected) + " bytes) but the file has " +
                                   std::to_string(bytes.size()) + " bytes";
    if (!startsWithSolid(bytes)) {
      throw MeshFormatError(binaryView +
                            ", and it does not start with 'solid' as an ASCII STL would");
    }
    if (bytes.find('\0') != std::string_view::npos) {
      throw MeshFormatError("starts with 'solid' but contains NUL bytes, so it is not an ASCII "
                            "STL; " +
                            binaryView);
    }
  } else if (!startsWithSolid(bytes)) {
    throw MeshFormatError("is too short for a binary STL (" + std::to_string(bytes.size()) +
                          " bytes; the header alone is 84) and does not start with 'solid' as an "
                          "ASCII STL would");
  }
  return asciiStl(checkedText(bytes, "STL"));
}

} // namespace qv
