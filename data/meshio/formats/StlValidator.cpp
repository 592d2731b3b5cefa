#include "meshio/formats/StlValidator.h"

#include "fileio/FileNames.h"
#include "mesh/FaceList.h"
#include "mesh/PointIds.h"
#include "meshio/formats/LittleEndian.h"
#include "meshio/formats/TextScan.h"

#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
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
// list of every corner is held, and counts what the face list needs.
class StlMerger {
public:
  explicit StlMerger(std::size_t expectedTriangles) : ids_(expectedTriangles) {
    scan_.arrays.faceIndices.reserve(3 * expectedTriangles);
  }

  void addTriangle(const float corners[9]) {
    face_.clear();
    for (int c = 0; c < 3; ++c) {
      std::uint32_t key[3];
      for (int a = 0; a < 3; ++a) {
        float f = corners[3 * c + a];
        if (f == 0.0f) {
          f = 0.0f; // one zero, as OpenMesh's comparison has
        }
        std::memcpy(&key[a], &f, 4);
      }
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
    faceList_.add(face_, FaceList::Repeats::Drop);
  }

  MeshFileScan finish(std::string detail) {
    if (faceList_.faces() == 0) {
      throw MeshFormatError("contains no triangles");
    }
    scan_.canonicalExtension = "stl";
    scan_.detail = std::move(detail);
    scan_.vertices = ids_.size();
    scan_.faces = faceList_.faces();
    scan_.degenerateFaces = faceList_.degenerate();
    scan_.unreferencedVertices = faceList_.unreferenced(ids_.size());
    scan_.countNonManifoldEdges = [list = std::make_shared<FaceList>(std::move(faceList_))] {
      return list->nonManifoldEdges();
    };
    return std::move(scan_);
  }

private:
  MeshFileScan scan_;
  PointIds ids_; // a closed triangle mesh has about half as many vertices as corners
  FaceList faceList_;
  std::vector<std::uint32_t> face_;
};

MeshFileScan binaryStl(std::string_view bytes, std::size_t triangles) {
  StlMerger merger(triangles);
  float corners[9];
  for (std::size_t t = 0; t < triangles; ++t) {
    const char* rec = bytes.data() + kHeader + kTriangle * t;
    for (int i = 0; i < 9; ++i) {
      const std::uint32_t bits = loadLE32(rec + 12 + 4 * i);
      float f = 0.0f;
      std::memcpy(&f, &bits, 4);
      if (!std::isfinite(f)) {
        throw MeshFormatError("triangle " + std::to_string(t) + " has a non-finite coordinate (" +
                              floatText(f) + ")");
      }
      corners[i] = f;
    }
    merger.addTriangle(corners);
  }
  return merger.finish("binary STL");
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

MeshFileScan validateStl(std::string_view bytes) {
  if (bytes.size() >= kHeader) {
    const std::uint64_t declared = loadLE32(bytes.data() + 80);
    const std::uint64_t expected = kHeader + kTriangle * declared;
    if (expected == bytes.size()) {
      return binaryStl(bytes, static_cast<std::size_t>(declared));
    }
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
