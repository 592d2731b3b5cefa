// SPDX-License-Identifier: BSD-3-Clause
// The boundaries of every format, exactly (issue 29): an index equal to the
// point count (one past the last), a count one more than the file holds, an
// offset one past the end. A check written `>` where `>=` is meant, or one
// that reads one record too far, fails one of these.
#include "HostileCases.h"

namespace qvtest {
namespace {

const std::string kTri = "0 0 0\n1 0 0\n0 1 0\n";

std::string ply(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\n" + elements + "end_header\n";
}
const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";
const std::string kFaces = "property list uchar int vertex_indices\n";

// Binary little-endian PLY: 3 vertices, `faces` declared; `indices` written
// as one face (its count first).
std::string binaryPly(int vertices, int faces, const std::vector<int>& indices, int listCount) {
  Bytes b;
  b.text(ply("binary_little_endian", "element vertex " + std::to_string(vertices) + "\n" + kXyz +
                                         "element face " + std::to_string(faces) + "\n" + kFaces));
  b.f32(0).f32(0).f32(0).f32(1).f32(0).f32(0).f32(0).f32(1).f32(0);
  if (!indices.empty()) {
    b.u8(static_cast<std::uint8_t>(listCount));
    for (int i : indices) {
      b.i32(i);
    }
  }
  return b.str();
}

std::string vtpTriangle(const std::string& points, const std::string& pointCount,
                        const std::string& connectivity, const std::string& offsets) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\"><PolyData><Piece "
         "NumberOfPoints=\"" +
         pointCount +
         "\" NumberOfPolys=\"1\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
         "format=\"ascii\">" +
         points +
         "</DataArray></Points><Polys><DataArray type=\"Int32\" Name=\"connectivity\" "
         "format=\"ascii\">" +
         connectivity + "</DataArray><DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">" +
         offsets + "</DataArray></Polys></Piece></PolyData></VTKFile>\n";
}

std::string vtuTetra(const std::string& pointCount, const std::string& offsets) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\">"
         "<UnstructuredGrid><Piece NumberOfPoints=\"" +
         pointCount +
         "\" NumberOfCells=\"1\"><Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
         "format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points><Cells><DataArray "
         "type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray><DataArray "
         "type=\"Int32\" Name=\"offsets\" format=\"ascii\">" +
         offsets +
         "</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">10</DataArray>"
         "</Cells></Piece></UnstructuredGrid></VTKFile>\n";
}

} // namespace

std::vector<HostileCase> boundaryCases() {
  OmQuad omIndex = omQuad();
  omIndex.halfedges[0][1] = 4; // to vertex 4 of 4
  OmQuad omMore = omQuad();
  omMore.faces = 2; // one face in the file
  const std::string legacy = "# vtk DataFile Version 3.0\nb\nASCII\nDATASET POLYDATA\n";
  return {
      {"obj-index-one-past-the-last.obj", "OBJ face naming vertex 4 of 3 (1-based)",
       "v " + std::string("0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"),
       "face 1 (line 4) refers to vertex 4 but there are 3 vertices"},
      {"obj-relative-index-one-before-the-first.obj", "OBJ face naming vertex -4 of 3",
       "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n",
       "face 1 (line 4) refers to vertex -4 but only 3 vertices precede it"},
      {"off-index-equal-to-count.off", "OFF face naming vertex 3 of 3",
       "OFF\n3 1 0\n" + kTri + "3 0 1 3\n",
       "face 0 (line 6) refers to vertex 3 but there are 3 vertices"},
      {"off-vertex-count-one-past.off", "OFF header `4 0 0` with 3 vertices", "OFF\n4 0 0\n" + kTri,
       "header declares 4 vertices but the file has room for at most 3"},
      {"off-face-count-one-past.off", "OFF header `3 2 0` with 1 face",
       "OFF\n3 2 0\n" + kTri + "3 0 1 2\n",
       "header declares 2 faces but the file has room for at most 1"},
      {"ply-index-equal-to-count-ascii.ply", "ASCII PLY face naming vertex 3 of 3",
       ply("ascii", "element vertex 3\n" + kXyz + "element face 1\n" + kFaces) + kTri + "3 0 1 3\n",
       "face 0 refers to vertex 3 but there are 3 vertices"},
      {"ply-index-equal-to-count-le.ply", "binary PLY face naming vertex 3 of 3",
       binaryPly(3, 1, {0, 1, 3}, 3), "face 0 refers to vertex 3 but there are 3 vertices"},
      {"ply-vertex-count-one-past.ply", "binary PLY declaring 4 vertices, holding 3",
       binaryPly(4, 0, {}, 0), "header declares 4 vertices but the file has room for at most 3"},
      {"ply-face-count-one-past.ply", "binary PLY declaring 2 faces, holding 1",
       binaryPly(3, 2, {0, 1, 2}, 3), "PLY data ends inside face 1 (the header declares 2 faces)"},
      {"ply-list-count-one-past.ply", "binary PLY face of 4 indices holding 3",
       binaryPly(3, 1, {0, 1, 2}, 4), "face 0 says it has 4 vertices but the file ends first"},
      {"stl-count-one-past.stl", "binary STL whose header says 2 triangles and holds 1",
       [] {
         std::string s = binaryStl({Triangle{0, 0, 0, 1, 0, 0, 0, 1, 0}});
         s[80] = 2;
         return s;
       }(),
       "as a binary STL its header declares 2 triangles (184 bytes) but the"},
      {"om-index-equal-to-count.om", "OM halfedge to vertex 4 of 4", omFile(omIndex),
       "halfedge 0 points to vertex 4 but there are 4 vertices"},
      {"om-face-count-one-past.om", "OM header of 2 faces holding 1", omFile(omMore),
       "face 1 refers to halfedge 28 but there are 8 halfedges"},
      {"vtk-points-count-one-past.vtk", "legacy `POINTS 4` holding 3",
       legacy + "POINTS 4 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\n",
       "legacy VTK POINTS has an invalid value 'POLYGONS'"},
      {"vtp-index-equal-to-count.vtp", "XML polydata triangle naming point 3 of 3",
       vtpTriangle("0 0 0 1 0 0 0 1 0", "3", "0 1 3", "3"),
       "one of its polygons refers to point 3 but there are 3 points"},
      {"vtp-points-count-one-past.vtp", "XML polydata NumberOfPoints 4 holding 3",
       vtpTriangle("0 0 0 1 0 0 0 1 0", "4", "0 1 2", "3"),
       "VTK's reader refused it: Cannot read points array from Points in"},
      {"vtp-offset-one-past-the-end.vtp", "XML polydata offset 4 past its 3 connectivity entries",
       vtpTriangle("0 0 0 1 0 0 0 1 0", "3", "0 1 2", "4"),
       "VTK's reader refused it: Cannot read cell connectivity from Polys in"},
      {"vtu-points-count-one-past.vtu", "XML grid NumberOfPoints 5 holding 4", vtuTetra("5", "4"),
       "VTK's reader refused it: Cannot read points array from Points in"},
      {"vtu-offset-one-past-the-end.vtu", "XML grid offset 5 past its 4 connectivity entries",
       vtuTetra("4", "5"), "VTK's reader refused it: Cannot read cell connectivity from Cells in"},
      {"vti-values-one-short.vti", "XML image of 8 points whose array holds 7 values",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\"><ImageData "
       "WholeExtent=\"0 1 0 1 0 1\" Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 1 0 1 0 "
       "1\"><PointData><DataArray type=\"Float32\" Name=\"t\" format=\"ascii\">1 2 3 4 5 6 7"
       "</DataArray></PointData></Piece></ImageData></VTKFile>\n",
       "VTK's reader refused it: Error reading extent 0 1 0 1 0 1 from piece 0"},
  };
}

} // namespace qvtest
