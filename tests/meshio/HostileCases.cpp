// SPDX-License-Identifier: BSD-3-Clause
#include "HostileCases.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

namespace qvtest {
namespace {

using K = HostileCase::Kind;

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string kTriangleOffBody = "0 0 0\n1 0 0\n0 1 0\n";

std::string plyHeader(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\n" + elements + "end_header\n";
}

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";
const std::string kFaceList = "property list uchar int vertex_indices\n";

// Binary PLY: a triangle whose faces carry colours (OpenMesh writes out of
// bounds for those when an index is out of range).
std::string binaryPlyBadIndex(bool bigEndian) {
  Bytes b(bigEndian);
  b.text(plyHeader(bigEndian ? "binary_big_endian" : "binary_little_endian",
                   "element vertex 3\n" + kXyz + "element face 1\n" + kFaceList +
                       "property uchar red\nproperty uchar green\nproperty uchar blue\n"));
  b.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0);
  b.u8(3).i32(0).i32(1).i32(1000000).u8(255).u8(0).u8(0);
  return b.str();
}

std::vector<HostileCase> pathCases() {
  return {
      {"missing.obj", "a path that does not exist", "", "no such file", K::Missing},
      {"folder.ply", "a directory named like a mesh", "", "is a directory", K::Directory},
      {"empty.off", "an empty file", "", "is empty"},
      {"mesh.xyz", "an unknown extension", "v 0 0 0\n",
       "has an unknown extension '.xyz'; quatview reads .obj, .off, .ply, .stl, .om, .vtp, .vtk, "
       ".vtu, .vti, .vts, .vtr, .pvtu, .pvtp, .pvts, .pvti, .pvtr and .vtm files"},
      {"noextension", "no extension at all", "v 0 0 0\n", "has no extension"},
  };
}

std::vector<HostileCase> objCases() {
  const std::string normals = "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\n";
  const std::string texcoords = "vt 0 0\nvt 1 0\nvt 0 1\n";
  return {
      {"obj-normal-ref-huge.obj", "face `f 1//1 2//2 1000000//3` with normals",
       kTriangleObj + normals + "f 1//1 2//2 1000000//3\n",
       "face 1 (line 7) refers to vertex 1000000 but there are 3 vertices"},
      {"obj-texcoord-ref-huge.obj", "face `f 1/1 2/2 1000000/3` with texture coordinates",
       kTriangleObj + texcoords + "f 1/1 2/2 1000000/3\n",
       "face 1 (line 7) refers to vertex 1000000 but there are 3 vertices"},
      {"obj-normal-out-of-range.obj", "normal index past the last `vn`",
       kTriangleObj + normals + "f 1//1 2//2 3//7\n", "refers to normal 7 but there are 3 normals"},
      {"obj-texcoord-out-of-range.obj", "texture index past the last `vt`",
       kTriangleObj + texcoords + "f 1/1 2/2 3/9\n",
       "refers to texture coordinate 9 but there are 3 texture coordinates"},
      {"obj-negative-index.obj", "relative index before the first vertex",
       kTriangleObj + "f -1 -2 -5\n", "refers to vertex -5 but only 3 vertices precede it"},
      {"obj-zero-index.obj", "index 0", kTriangleObj + "f 0 1 2\n",
       "refers to vertex 0; OBJ counts from 1"},
      {"obj-nan.obj", "NaN coordinate", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
       "vertex 2 (line 2) has a non-finite coordinate (nan)"},
      {"obj-inf.obj", "infinite coordinate", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n",
       "vertex 2 (line 2) has a non-finite coordinate (inf)"},
      {"obj-huge-coordinate.obj", "coordinate beyond float range", "v 1e39 0 0\n",
       "vertex 1 (line 1) has a coordinate outside the float range (1e39)"},
      {"obj-garbage-coordinate.obj", "a word where a number belongs", "v 1 abc 0\n",
       "vertex 1 (line 1) has an invalid coordinate 'abc'"},
      {"obj-short-vertex.obj", "vertex with two coordinates", "v 1 2\n",
       "vertex 1 (line 1) has 2 coordinates; a vertex needs 3"},
      {"obj-bad-reference.obj", "face corner that is not an index", kTriangleObj + "f 1 2 x\n",
       "face 1 (line 4) has an invalid vertex reference 'x'"},
      {"obj-degenerate-only.obj", "only faces with repeated vertices",
       kTriangleObj + "f 1 1 1\nf 2 2\n",
       "none of its 2 faces can be loaded: each has fewer than 3 distinct vertices"},
      {"obj-no-vertices.obj", "comments and names only", "# nothing\no empty\n",
       "contains no vertices"},
      {"obj-binary.obj", "binary bytes in a text file", std::string("v 0 0 0\n\0\0\0", 11),
       "contains a NUL byte at offset 8, so it is not a text OBJ file"},
      {"obj-line-continuation.obj", "a backslash line continuation", "v 0 0 \\\n0\n",
       "line continuation is not supported"},
  };
}

std::vector<HostileCase> offCases() {
  return {
      {"off-huge-counts.off", "header `1000000000 1000000000 0`",
       "OFF\n1000000000 1000000000 0\n" + kTriangleOffBody + "3 0 1 2\n",
       "header declares 1000000000 vertices but the file has room for at most 4"},
      {"off-negative-counts.off", "header `-1 -1 0`", "OFF\n-1 -1 0\n" + kTriangleOffBody,
       "header has a negative vertex count (-1)"},
      {"off-huge-face-count.off", "header `3 1000000000 0` with one real face",
       "OFF\n3 1000000000 0\n" + kTriangleOffBody + "3 0 1 2\n",
       "header declares 1000000000 faces but the file has room for at most 1"},
      {"coff-bad-index.off", "COFF with face colours and an out-of-range index",
       "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 7 255 0 0\n",
       "face 0 (line 6) refers to vertex 7 but there are 3 vertices"},
      {"off-nan.off", "NaN coordinate", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n",
       "vertex 1 (line 4) has a non-finite coordinate (nan)"},
      {"off-no-header.off", "counts without the OFF keyword", "3 1 0\n" + kTriangleOffBody,
       "does not start with an OFF header"},
      {"off-truncated.off", "file ends before the last vertex", "OFF\n3 1 0\n0 0 0\n1 0 0\n",
       "header declares 3 vertices but the file has room for at most 2"},
      {"off-short-face.off", "face line with fewer indices than it says",
       "OFF\n3 1 0\n" + kTriangleOffBody + "3 0 1\n",
       "face 0 (line 6) says it has 3 vertices but lists 2"},
      {"off-binary.off", "binary OFF", "OFF BINARY\n3 1 0\n", "is a binary OFF file"},
      {"off-4d.off", "4D vertices (4OFF)", "4OFF\n1 0 0\n0 0 0 1\n",
       "declares vertices that are not 3D (4OFF/nOFF)"},
      {"off-bad-count.off", "a word for a count", "OFF\nthree 1 0\n",
       "header has an invalid vertex count 'three'"},
      {"off-short-vertex.off", "vertex with two numbers", "OFF\n3 0 0\n0 0\n1 0 0\n0 1 0\n",
       "vertex 0 (line 3) has 2 values; this OFF variant needs at least 3"},
  };
}

std::vector<HostileCase> plyCases() {
  const std::string asciiTriangle = "0 0 0\n1 0 0\n0 1 0\n";
  std::string bigComment = "ply\nformat ascii 1.0\n";
  while (bigComment.size() < 70000) {
    bigComment += "comment this header never ends\n";
  }
  Bytes hugeVertices;
  hugeVertices.text(plyHeader("binary_little_endian", "element vertex 1000000000\n" + kXyz +
                                                          "element face 0\n" + kFaceList));
  for (int i = 0; i < 36; ++i) {
    hugeVertices.f32(float(i));
  }
  Bytes hugeFaces;
  hugeFaces.text(plyHeader("binary_little_endian",
                           "element vertex 3\n" + kXyz + "element face 1000000000\n" + kFaceList));
  hugeFaces.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0);
  hugeFaces.u8(3).i32(0).i32(1).i32(2);
  Bytes strips;
  strips.text(plyHeader("binary_little_endian",
                        "element vertex 3\n" + kXyz +
                            "element tristrips 1\nproperty list int int vertex_indices\n"));
  strips.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0);
  strips.i32(5).i32(0).i32(1).i32(-1).i32(2).i32(7);
  Bytes truncated;
  truncated.text(plyHeader("binary_little_endian", "element vertex 3\n" + kXyz +
                                                       "element face 2\n" + kFaceList +
                                                       "property uchar flags\n"));
  truncated.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0);
  truncated.u8(3).i32(0).i32(1).i32(2).u8(0).u8(3).i32(0).i32(2).i32(1);
  Bytes nanBinary;
  nanBinary.text(plyHeader("binary_little_endian", "element vertex 2\n" + kXyz));
  nanBinary.f32(0).f32(0).f32(0).f32(std::numeric_limits<float>::quiet_NaN()).f32(0).f32(0);
  Bytes negativeCount;
  negativeCount.text(plyHeader("binary_little_endian",
                               "element vertex 3\n" + kXyz +
                                   "element face 1\nproperty list int int vertex_indices\n"));
  negativeCount.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0);
  negativeCount.i32(-1).i32(0);
  const std::string tri = "element vertex 3\n" + kXyz + "element face 1\n" + kFaceList;
  return {
      {"ply-no-end-header.ply", "header without end_header",
       "ply\nformat ascii 1.0\nelement vertex 3\n" + kXyz + asciiTriangle,
       "PLY header has no end_header within the first 65536 bytes"},
      {"ply-endless-header.ply", "70 KB of header comments", bigComment,
       "PLY header has no end_header within the first 65536 bytes"},
      {"ply-huge-vertex-count.ply", "binary, `element vertex 1000000000`", hugeVertices.str(),
       "header declares 1000000000 vertices but the file has room for at most 12"},
      {"ply-huge-vertex-count-ascii.ply", "ASCII, `element vertex 1000000000`",
       plyHeader("ascii", "element vertex 1000000000\n" + kXyz) + asciiTriangle,
       "header declares 1000000000 vertices but the file has room for at most 3"},
      {"ply-huge-face-count.ply", "binary, `element face 1000000000`", hugeFaces.str(),
       "header declares 1000000000 faces but the file has room for at most 13"},
      {"ply-tristrips-bad-index.ply", "a triangle strip naming a vertex that does not exist",
       strips.str(), "'tristrips' record 0 refers to vertex 7 but there are 3 vertices"},
      {"ply-truncated-ascii.ply", "ASCII, ends after 2 of 3 vertices",
       plyHeader("ascii", tri) + "0 0 0\n1 0 0\n",
       "header declares 3 vertices but the file has room for at most 2"},
      {"ply-truncated-face.ply", "ASCII, ends inside a face list",
       plyHeader("ascii", tri) + asciiTriangle + "3 0 1\n",
       "face 0 says it has 3 vertices but the file ends first"},
      {"ply-truncated-binary.ply", "binary, ends inside the last face", truncated.str(),
       "PLY data ends inside face 1 (the header declares 2 faces)"},
      {"ply-bad-index-le.ply", "binary little-endian, face colours, index 1000000",
       binaryPlyBadIndex(false), "face 0 refers to vertex 1000000 but there are 3 vertices"},
      {"ply-bad-index-be.ply", "binary big-endian, face colours, index 1000000",
       binaryPlyBadIndex(true), "face 0 refers to vertex 1000000 but there are 3 vertices"},
      {"ply-negative-index.ply", "ASCII, index -1",
       plyHeader("ascii", tri) + asciiTriangle + "3 0 1 -1\n",
       "face 0 refers to vertex -1 but there are 3 vertices"},
      {"ply-nan-ascii.ply", "ASCII, NaN coordinate",
       plyHeader("ascii", tri) + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n",
       "vertex 1 has a non-finite coordinate (nan)"},
      {"ply-nan-binary.ply", "binary, NaN coordinate", nanBinary.str(),
       "vertex 1 has a non-finite coordinate (nan)"},
      {"ply-unknown-format.ply", "`format binary_middle_endian`",
       "ply\nformat binary_middle_endian 1.0\nend_header\n",
       "unknown PLY format 'binary_middle_endian'"},
      {"ply-no-magic.ply", "does not start with `ply`", "PLX\nformat ascii 1.0\nend_header\n",
       "does not start with 'ply'"},
      {"ply-no-magic-no-end.ply", "neither `ply` nor `end_header` (70 bytes)",
       "format ascii 1.0\nelement vertex 3\n" + kXyz,
       "does not start with 'ply' (first line: 'format ascii 1.0')"},
      {"ply-unknown-type.ply", "property of type float128",
       plyHeader("ascii", "element vertex 1\nproperty float128 x\n") + "0\n",
       "property 'x' has unknown type 'float128'"},
      {"ply-no-z.ply", "vertices without z",
       plyHeader("ascii", "element vertex 1\nproperty float x\nproperty float y\n") + "0 0\n",
       "PLY vertex element has no scalar 'z' property"},
      {"ply-float-indices.ply", "face indices stored as float",
       plyHeader("ascii", "element vertex 3\n" + kXyz +
                              "element face 1\nproperty list uchar float vertex_indices\n") +
           asciiTriangle + "3 0 1 2\n",
       "vertex indices must be integers"},
      {"ply-noninteger-index.ply", "ASCII, index 2.5",
       plyHeader("ascii", tri) + asciiTriangle + "3 0 1 2.5\n",
       "face 0 has an invalid vertex index '2.5'"},
      {"ply-negative-list-count.ply", "binary, face with -1 vertices", negativeCount.str(),
       "face 0 has an invalid list length '-1' for 'vertex_indices'"},
      {"ply-bad-element-count.ply", "`element vertex -5`",
       plyHeader("ascii", "element vertex -5\n" + kXyz),
       "element 'vertex' has an invalid count '-5'"},
      {"ply-property-before-element.ply", "property before any element",
       plyHeader("ascii", kXyz + "element vertex 1\n") + "0 0 0\n", "property before any element"},
      {"ply-no-properties.ply", "4000000000 records of an element without properties",
       plyHeader("ascii", "element junk 4000000000\nelement vertex 1\n" + kXyz) + "0 0 0\n",
       "PLY element 'junk' has 4000000000 records but no properties"},
      {"ply-no-vertex.ply", "faces but no vertex element",
       plyHeader("ascii", "element face 1\n" + kFaceList) + "3 0 1 2\n",
       "PLY header declares no vertex element"},
  };
}

std::vector<HostileCase> stlCases() {
  const std::vector<Triangle> cube = cubeTriangles();
  std::string hugeCount = binaryStl({cube[0]});
  hugeCount[80] = '\x00';
  hugeCount[81] = '\xca';
  hugeCount[82] = '\x9a';
  hugeCount[83] = '\x3b'; // 1000000000
  std::vector<Triangle> nanTri = {cube[0]};
  nanTri[0][4] = std::numeric_limits<float>::quiet_NaN();
  const std::string facet = "solid x\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n";
  return {
      {"stl-size-mismatch.stl", "binary STL with 16 stray bytes",
       binaryStl(cube, "cube") + std::string(16, 'x'),
       "as a binary STL its header declares 12 triangles (684 bytes) but the file has 700 bytes, "
       "and it does not start with 'solid' as an ASCII STL would"},
      {"stl-huge-count.stl", "binary STL header says 1000000000 triangles", hugeCount + "\n",
       "header declares 1000000000 triangles (50000000084 bytes) but the file has 135 bytes"},
      {"stl-solid-binary.stl", "binary STL whose header starts with `solid`, wrong size",
       binaryStl(cube, "solid cube") + "xx",
       "starts with 'solid' but contains NUL bytes, so it is not an ASCII STL"},
      {"stl-nan-binary.stl", "binary STL, NaN coordinate", binaryStl(nanTri),
       "triangle 0 has a non-finite coordinate (nan)"},
      {"stl-nan-ascii.stl", "ASCII STL, NaN coordinate",
       facet + "  vertex nan 0 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid x\n",
       "facet 0 (line 2) has a non-finite coordinate (nan)"},
      {"stl-quad-facet.stl", "ASCII STL facet with 4 vertices",
       facet + "  vertex 1 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n endloop\nendfacet\nendsolid x\n",
       "facet 0 (line 2) has 4 vertices; STL facets are triangles"},
      {"stl-truncated-ascii.stl", "ASCII STL that ends inside a facet", facet + "  vertex 1 0 0\n",
       "ASCII STL ends inside facet 0 (line 2)"},
      {"stl-empty-ascii.stl", "ASCII STL without facets", "solid x\nendsolid x\n",
       "contains no triangles"},
      {"stl-empty-binary.stl", "binary STL with 0 triangles", binaryStl({}),
       "contains no triangles"},
      {"stl-too-short.stl", "5 bytes", "hello",
       "is too short for a binary STL (5 bytes; the header alone is 84)"},
      {"stl-garbage-ascii.stl", "ASCII STL with a stray word", facet + "  foo\n",
       "ASCII STL line 5: expected 'vertex' or 'endloop' in facet 0 (line 2), found 'foo'"},
  };
}

std::vector<HostileCase> omCases() {
  OmQuad newer = omQuad();
  newer.version = (3 << 5) | 2;
  OmQuad huge = omQuad();
  huge.vertices = 1000000000;
  const std::string good = omFile(omQuad());
  OmQuad badVertex = omQuad();
  badVertex.halfedges[0][1] = 99;
  OmQuad badNext = omQuad();
  badNext.halfedges[0][0] = -1;
  OmQuad early = omQuad();
  early.topologyBeforePositions = true;
  OmQuad twice = omQuad();
  twice.halfedges[0][0] = 4; // halfedge 4 becomes the next of halfedges 0 and 2
  std::string nanPoint = good;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&nanPoint[16 + 2 + 12], &nan, 4); // x of vertex 1 (the file is little-endian)
  OmQuad unknown = omQuad();
  unknown.extraChunk = 0x16a0; // vertex entity, type 5: not a chunk type OpenMesh reads
  return {
      {"om-bad-magic.om", "does not start with `OM`", "XM" + good.substr(2),
       "does not start with the OpenMesh 'OM' signature"},
      {"om-new-version.om", "file format version 3.2", omFile(newer),
       "uses .om version 3.2; this OpenMesh reads up to 2.2"},
      {"om-huge-vertex-count.om", "header says 1000000000 vertices", omFile(huge),
       "header declares 1000000000 vertices but the file has room for at most 7"},
      {"om-truncated.om", "cut in the middle of the halfedge topology", good.substr(0, 80),
       "OM chunk 1 (halfedge topology) runs past the end of the file (needs 24 bytes, 12 left)"},
      {"om-nan.om", "NaN coordinate", nanPoint, "vertex 1 has a non-finite coordinate (nan)"},
      {"om-bad-halfedge.om", "halfedge pointing to vertex 99", omFile(badVertex),
       "halfedge 0 points to vertex 99 but there are 4 vertices"},
      {"om-next-minus-one.om", "halfedge whose next is -1", omFile(badNext),
       "halfedge 0 has next halfedge -1 but there are 8"},
      {"om-topology-first.om", "vertex topology before the positions", omFile(early),
       "OM chunk 0 (vertex topology) comes before the vertex positions"},
      {"om-inconsistent.om", "two halfedges with the same next", omFile(twice),
       "OM topology is inconsistent: halfedge 4 is the next of two halfedges"},
      {"om-unknown-chunk.om", "a chunk type OpenMesh cannot skip", omFile(unknown),
       "is a chunk this reader cannot skip safely"},
  };
}

} // namespace

std::string repeated(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) {
    out += s;
  }
  return out;
}

// An ASCII .vtu of the 4 points of a unit tetrahedron's corners with the
// given cells (and more cell arrays, such as a polyhedron's faces).
std::string vtuCells(const std::string& connectivity, const std::string& offsets,
                     const std::string& types, const std::string& more) {
  const int cells = static_cast<int>(std::count(types.begin(), types.end(), ' ')) + 1;
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n"
         "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"" +
         std::to_string(cells) +
         "\">\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
         "0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n<Cells>\n<DataArray type=\"Int64\" "
         "Name=\"connectivity\" format=\"ascii\">" +
         connectivity +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">" + offsets +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">" + types +
         "</DataArray>\n" + more + "</Cells></Piece></UnstructuredGrid></VTKFile>\n";
}

// VTK files: bounded before VTK's readers allocate, checked before anything
// walks their cells (formats/VtkPrecheck.h, VtkParser.h).
std::vector<HostileCase> vtkCases() {
  const std::string head = "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET POLYDATA\n";
  const std::string tri = "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n";
  const std::string grid = "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET UNSTRUCTURED_GRID\n"
                           "POINTS 4 float\n0 0 0 1 0 0 0 1 0 0 0 1\n";
  const std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">\n";
  return {
      {"vtk-huge-points.vtk", "legacy, `POINTS 900000000` in a 90-byte file",
       head + "POINTS 900000000 float\n0 0 0\n",
       "legacy VTK POINTS declares 900000000, more than its 87 bytes can hold"},
      {"vtk-negative-count.vtk", "legacy, `POLYGONS -1 4`", head + tri + "POLYGONS -1 4\n3 0 1 2\n",
       "legacy VTK POLYGONS has an invalid count '-1'"},
      {"vtk-index-out-of-range.vtk", "legacy polygon refers to point 7 of 3",
       head + tri + "POLYGONS 1 4\n3 0 1 7\n", "refers to point 7 but there are 3 points"},
      {"vtk-index-equal-to-count.vtk", "legacy polygon refers to point 3 of 3 (one past the last)",
       head + tri + "POLYGONS 1 4\n3 0 1 3\n", "refers to point 3 but there are 3 points"},
      {"vtk-one-cell-too-many.vtk", "legacy `POLYGONS 2 4` holding one polygon",
       head + tri + "POLYGONS 2 4\n3 0 1 2\n", "POLYGONS lists fewer than its 2 cells"},
      {"vtk-offset-past-the-end.vtk", "legacy 5.1, an offset one past its connectivity",
       "# vtk DataFile Version 5.1\nhostile\nASCII\nDATASET POLYDATA\n" + tri +
           "POLYGONS 2 3\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2\n",
       "POLYGONS OFFSETS has an invalid count or offset 4"},
      {"vtk-polyhedron.vtk", "legacy grid with a polyhedron cell (type 42)",
       grid + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n42\n",
       "cell 0 is a polyhedron (42), which quatview reads from .vtu files"},
      {"vtk-lines-only.vtk", "legacy polydata with lines only", head + tri + "LINES 1 3\n2 0 1\n",
       "has no surface, only 1 line"},
      {"vtk-nan-point.vtk", "legacy, NaN coordinate",
       head + "POINTS 3 float\n0 0 0 nan 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
       "point 1 has a coordinate that is not a finite float"},
      {"vtk-cut-in-polygons.vtk", "legacy, ends inside POLYGONS (VTK 9.1's reader crashes)",
       "# vtk DataFile Version 3.0\n\nASCII\nDATASET POLYDATA\nPOLYGONS 4\n3",
       "legacy VTK POLYGONS declares 3 values but the file can hold at most 0"},
      {"vtk-short-scalars.vtk", "legacy, 3 points but 2 scalar values (VTK 9.1 reads garbage)",
       head + tri +
           "POLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\nSCALARS t float 1\nLOOKUP_TABLE default\n1 2\n",
       "ends after 2 of its 3 values"},
      {"vtk-binary-cut.vtk", "binary, POINTS data cut short",
       "# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 3 float\n" +
           std::string(20, '\0'),
       "legacy VTK POINTS declares 9 values but the file can hold at most 5"},
      {"vtk-structured-points.vtk", "legacy structured points 100000^3 and no data",
       "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET STRUCTURED_POINTS\n"
       "DIMENSIONS 100000 100000 100000\nSPACING 1 1 1\nORIGIN 0 0 0\n",
       "holds no data, and its outer surface alone would be 60000000000 faces"},
      {"vtk-structured-after-a-field.vtk",
       "binary structured points 100000^3 behind a FIELD array of unknown size",
       "# vtk DataFile Version 3.0\nhostile\nBINARY\nDATASET STRUCTURED_POINTS\n"
       "DIMENSIONS 100000 100000 100000\nFIELD f 1\nlabel 1 1 string\nabc\n",
       "holds no data, and its outer surface alone would be 60000000000 faces"},
      {"vtk-structured-short-data.vtk", "legacy structured points 2^3 with POINT_DATA 7",
       "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET STRUCTURED_POINTS\n"
       "DIMENSIONS 2 2 2\nSPACING 1 1 1\nORIGIN 0 0 0\nPOINT_DATA 7\n",
       "POINT_DATA 7 does not match its DIMENSIONS (8 points, 1 cells)"},
      {"vtk-structured-grid-points.vtk", "legacy structured grid 2x2x1 with 3 points",
       "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET STRUCTURED_GRID\nDIMENSIONS 2 2 1\n"
       "POINTS 3 float\n0 0 0 1 0 0 0 1 0\n",
       "POINTS lists 3 points for DIMENSIONS of 4"},
      {"vtk-rectilinear-coordinates.vtk",
       "legacy rectilinear grid, 3 x values for a dimension of 2",
       "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET RECTILINEAR_GRID\nDIMENSIONS 2 2 1\n"
       "X_COORDINATES 3 float\n0 1 2\n",
       "X_COORDINATES lists 3 values for a dimension of 2"},
      {"vtk-rectilinear-huge.vtk", "legacy rectilinear grid 20000^3 given by its coordinates alone",
       "# vtk DataFile Version 3.0\nhostile\nASCII\nDATASET RECTILINEAR_GRID\n"
       "DIMENSIONS 20000 20000 20000\n" +
           [] {
             std::string s;
             for (const char* axis : {"X", "Y", "Z"}) {
               s += std::string(axis) + "_COORDINATES 20000 float\n";
               for (int i = 0; i < 20000; ++i) {
                 s += std::to_string(i) + " ";
               }
               s += "\n";
             }
             return s;
           }(),
       "holds no data, and its outer surface alone would be 2400000000 faces"},
      {"vtp-appended-size-past-the-end.vtp",
       "XML, appended raw data whose size word claims 4 GB in a 500-byte file",
       "<VTKFile type=\"PolyData\" byte_order=\"LittleEndian\"><PolyData><Piece "
       "NumberOfPoints=\"3\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float32\" "
       "NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points><Polys>"
       "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2</DataArray>"
       "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3</DataArray></Polys>"
       "</Piece></PolyData><AppendedData encoding=\"raw\">_" +
           std::string("\xF0\xFF\xFF\xFF", 4) + std::string(36, '\0') +
           "</AppendedData></VTKFile>\n",
       "a binary DataArray claims 4294967280 bytes, more than the 62 left in the file"},
      {"vtu-entities.vtu", "XML declaring entities (they expand into elements no count sees)",
       "<?xml version=\"1.0\"?>\n<!DOCTYPE x [<!ENTITY e \"<a>&e;</a>\">]>\n"
       "<VTKFile type=\"UnstructuredGrid\">&e;</VTKFile>\n",
       "it declares a DOCTYPE or entities, which VTK files do not"},
      {"vti-compressed-empty.vti", "XML image 13001^3 with no arrays, naming a compressor",
       "<VTKFile type=\"ImageData\" compressor=\"vtkZLibDataCompressor\"><ImageData "
       "WholeExtent=\"0 13000 0 13000 0 13000\" Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece "
       "Extent=\"0 13000 0 13000 0 13000\"></Piece></ImageData></VTKFile>",
       "outer surface alone would be 1014156006 faces"},
      {"vti-huge-extent.vti", "XML image 100000^3 with one value",
       "<VTKFile type=\"ImageData\"><ImageData WholeExtent=\"0 99999 0 99999 0 99999\" "
       "Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 99999 0 99999 0 99999\"><PointData>"
       "<DataArray type=\"Float32\" Name=\"t\" format=\"ascii\">1</DataArray></PointData>"
       "</Piece></ImageData></VTKFile>",
       "makes 1000000000000000 points whose arrays need 1000000000000000 values"},
      {"vts-no-points.vts", "XML structured grid without its <Points>",
       "<VTKFile type=\"StructuredGrid\"><StructuredGrid WholeExtent=\"0 1 0 1 0 0\">"
       "<Piece Extent=\"0 1 0 1 0 0\"></Piece></StructuredGrid></VTKFile>",
       "its <Points> must hold one DataArray with NumberOfComponents=\"3\""},
      {"vtr-two-coordinates.vtr", "XML rectilinear grid with two coordinate arrays",
       "<VTKFile type=\"RectilinearGrid\"><RectilinearGrid WholeExtent=\"0 1 0 1 0 0\">"
       "<Piece Extent=\"0 1 0 1 0 0\"><Coordinates><DataArray type=\"Float32\" format=\"ascii\">"
       "0 1</DataArray><DataArray type=\"Float32\" format=\"ascii\">0 1</DataArray></Coordinates>"
       "</Piece></RectilinearGrid></VTKFile>",
       "its <Coordinates> must hold three DataArrays"},
      {"vtk-not-vtk.vtk", "not a legacy VTK file", "solid x\nendsolid x\n",
       "is not a legacy VTK file"},
      {"vtk-bad-cell-type.vtk", "legacy grid with cell type 99",
       grid + "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n99\n",
       "cell 0 has VTK cell type 99, which quatview does not read"},
      {"vtk-short-tetra.vtk", "legacy grid, a tetrahedron of 3 points",
       grid + "CELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n10\n", "cell 0 of type 10 has 3 points"},
      {"vtp-huge-points.vtp", "XML, `NumberOfPoints=\"99999999999\"`",
       xml + "<PolyData><Piece NumberOfPoints=\"99999999999\" NumberOfPolys=\"1\">"
             "</Piece></PolyData></VTKFile>\n",
       "NumberOfPoints=\"99999999999\" is more than the file can hold"},
      {"vtp-truncated.vtp", "XML cut off after its first element", xml + "<PolyData>\n",
       "VTK XML structure: the XML does not parse"},
      {"vtu-cells-without-names.vtu", "XML grid whose Cells arrays have no names (VTK 9.1 crashes)",
       "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"1\" "
       "NumberOfCells=\"1\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
       "format=\"ascii\">0 0 0</DataArray></Points><Cells><DataArray type=\"Int32\">"
       "</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>",
       "<Cells> has no DataArray named 'connectivity'"},
      {"vtp-points-one-component.vtp", "XML points without NumberOfComponents=\"3\"",
       xml + "<PolyData><Piece NumberOfPoints=\"3\"><Points><DataArray type=\"Float32\">"
             "</DataArray></Points></Piece></PolyData></VTKFile>\n",
       "its <Points> must hold one DataArray with NumberOfComponents=\"3\""},
      {"vtp-compressed-huge-header.vtp", "XML, a zlib header claiming 4 billion blocks",
       "<VTKFile type=\"PolyData\" compressor=\"vtkZLibDataCompressor\"><PolyData>"
       "<Piece NumberOfPoints=\"1\"><Points><DataArray type=\"Float32\" "
       "NumberOfComponents=\"3\" format=\"binary\">/////wAAAAAAAAAA</DataArray></Points></Piece>"
       "</PolyData></VTKFile>",
       "a compressed DataArray's header lists 4294967295 blocks, more than the file can hold"},
      {"vtu-index-equal-to-count.vtu", "XML grid, a triangle refers to point 4 of 4",
       vtuCells("0 1 4", "3", "5", ""), "refers to point 4 but there are 4 points"},
      {"vtu-polyhedron-two-billion-faces.vtu",
       "XML polyhedron whose faces stream declares 2,000,000,000 faces (VTK 9.1 crashes)",
       vtuCells(
           "0 1 2 3", "4", "42",
           "<DataArray type=\"Int64\" Name=\"faces\" format=\"ascii\">2000000000 3 0 1 2 3 0 1 "
           "3 3 0 2 3 3 1 2 3</DataArray><DataArray type=\"Int64\" Name=\"faceoffsets\" "
           "format=\"ascii\">17</DataArray>"),
       "polyhedron cell 0 declares 2000000000 faces, more than its 16 values"},
      {"vtu-polyhedron-point-past-the-end.vtu", "XML polyhedron face refers to point 4 of 4",
       vtuCells("0 1 2 3", "4", "42",
                "<DataArray type=\"Int64\" Name=\"faces\" format=\"ascii\">4 3 0 1 2 3 0 1 3 3 0 2 "
                "3 3 1 2 4</DataArray><DataArray type=\"Int64\" Name=\"faceoffsets\" "
                "format=\"ascii\">17</DataArray>"),
       "face 3 refers to point 4 of 4"},
      {"vtu-deep-nesting.vtu", "XML of 200,000 nested elements (VTK 9.1 overflows its stack)",
       "<VTKFile type=\"UnstructuredGrid\">" + repeated("<a>", 200000) + repeated("</a>", 200000) +
           "</VTKFile>\n",
       "its elements nest more than 256 deep"},
  };
}

std::vector<HostileCase> hostileCases() {
  std::vector<HostileCase> all;
  for (auto part : {pathCases(), objCases(), offCases(), plyCases(), stlCases(), omCases(),
                    vtkCases(), boundaryCases(), appendedRawCases(), collectionCases()}) {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

std::string materialize(const HostileCase& c, const TempDir& dir) {
  switch (c.kind) {
  case HostileCase::Kind::Missing:
    return dir.file(c.file);
  case HostileCase::Kind::Directory:
    std::filesystem::create_directories(dir.path() / c.file);
    return dir.file(c.file);
  case HostileCase::Kind::File:
    break;
  }
  for (const CompanionFile& f : c.companions) {
    if (f.linkTo.empty()) {
      dir.write(f.name, f.bytes);
    } else {
      std::error_code ec;
      std::filesystem::remove(dir.path() / f.name, ec);
      std::filesystem::create_symlink(f.linkTo, dir.path() / f.name);
    }
  }
  return dir.write(c.file, c.bytes);
}

} // namespace qvtest
