// SPDX-License-Identifier: BSD-3-Clause
// Files OpenMesh 9.0 alone mishandles that quatview loads, with the counts
// and warnings expected (the second table of docs/reliability.md).
#include "HostileCases.h"

namespace qvtest {
namespace {

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";
const std::string kFaceList = "property list uchar int vertex_indices\n";
const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string kTriangleOffBody = "0 0 0\n1 0 0\n0 1 0\n";

std::string plyHeader(const std::string& format, const std::string& elements) {
  return "ply\nformat " + format + " 1.0\n" + elements + "end_header\n";
}

} // namespace

std::vector<AcceptedCase> acceptedCases() {
  qvtest::Bytes lists;
  lists.text("ply\nformat binary_little_endian 1.0\nelement vertex 3\n" + kXyz +
             "property list uchar float weights\nelement material 1\n"
             "property list uchar uchar name\nelement face 1\n" +
             kFaceList + "property list uchar float texcoord\nend_header\n");
  for (int i = 0; i < 3; ++i) {
    lists.f32(i == 1 ? 1.f : 0.f).f32(i == 2 ? 1.f : 0.f).f32(0).u8(1).f32(0.5f);
  }
  lists.u8(1).u8('m');
  lists.u8(3).i32(0).i32(1).i32(2).u8(2).f32(0).f32(1);
  qvtest::Bytes stripsAndFaces; // a face, then a strip that continues it
  stripsAndFaces.text(plyHeader("ascii", "element vertex 4\n" + kXyz + "element face 1\n" +
                                             kFaceList +
                                             "element tristrips 1\n"
                                             "property list int int vertex_indices\n"));
  stripsAndFaces.text("0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3 2\n");
  qvtest::Bytes strips; // igea.ply's layout: one record, -1 restarts, degenerate joins
  strips.text(plyHeader("binary_little_endian", "element vertex 6\n" + kXyz +
                                                    "element tristrips 1\n"
                                                    "property list int int vertex_indices\n"));
  for (int i = 0; i < 6; ++i) { // a 3 x 2 grid of points: x = i / 2, y = i % 2
    strips.f32(float(i / 2)).f32(float(i % 2)).f32(0);
  }
  // 0 1 2 3 4 5: four triangles; then -1 and a repeat that is only a join.
  for (int v : {10, 0, 1, 2, 3, 4, 5, -1, 4, 4, 5}) {
    strips.i32(v);
  }
  return {
      {"off-comment-after-header.off", "OFF with comments after the header and a vertex",
       qvtest::kCubeOff, 8, 6, ""},
      {"off-counts-on-header-line.off", "`OFF 3 1 0` on one line, a face colour",
       "OFF 3 1 0\n" + kTriangleOffBody + "3 0 1 2 255 0 0\n", 3, 1, ""},
      {"ply-comment-before-end-header.ply", "binary PLY whose header ends with a comment",
       binaryPlyTetrahedron(false), 4, 4, ""},
      {"ply-list-properties.ply", "lists on vertices, an extra element, texcoords on faces",
       lists.str(), 3, 1, ""},
      {"ply-tristrips-and-faces.ply", "faces and triangle strips", stripsAndFaces.str(), 4, 2, ""},
      {"ply-tristrips.ply", "triangle strips with a restart (like igea.ply)", strips.str(), 6, 4,
       ""},
      {"stl-solid-header-binary.stl", "binary STL whose 80-byte header starts with `solid`",
       binaryStl(cubeTriangles(), "solid cube"), 8, 12, ""},
      {"obj-missing-mtllib.obj", "OBJ naming a material file that does not exist", kCubeObj, 8, 6,
       ""},
      {"obj-lines.obj", "OBJ with polyline elements", kTriangleObj + "f 1 2 3\nl 1 2\n", 3, 1,
       "1 line, point or curve element was ignored"},
      {"obj-partial-normals.obj", "normals on some face corners only",
       kTriangleObj + "v 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 2 4 3\n", 4, 2,
       "1 vertex has no usable normal in the file; all normals were computed instead"},
      {"coff-partial-colours.off", "COFF where one vertex has no colour",
       "COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0\n0 1 0 0 0 255\n3 0 1 2\n", 3, 1,
       "vertex colours ignored: only 2 of 3 vertices have RGB values"},
      {"fin.off", "three triangles sharing one edge", kFinOff, 8, 3,
       "1 face was non-manifold and could not be attached"},
      {"bowtie.off", "two triangles sharing one vertex", kBowtieOff, 5, 2, ""},
      {"degenerate.off", "faces with a repeated vertex or two vertices",
       "OFF\n4 3 0\n" + kTriangleOffBody + "5 5 5\n3 0 1 2\n3 0 0 1\n2 1 2\n", 4, 1,
       "2 faces were dropped: they have fewer than 3 distinct vertices"},
      {"point-cloud.ply", "vertices without faces: a point cloud",
       plyHeader("ascii", "element vertex 2\n" + kXyz) + "0 0 0\n1 2 3\n", 2, 0, ""},
      {"point-cloud.obj", "OBJ of `v` lines only: a point cloud", "v 0 0 0\nv 1 2 3\nv 0 1 0\n", 3,
       0, ""},
      {"point-cloud.off", "OFF of 0 faces: a point cloud", "OFF\n3 0 0\n0 0 0\n1 2 3\n0 1 0\n", 3,
       0, ""},
      {"vtk-no-cells.vtk", "legacy polydata with points and no cells: a point cloud",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
       "0 0 0 1 0 0 0 1 0\n",
       3, 0, ""},
      {"vtp-no-cells.vtp", "XML polydata with points and no cells: a point cloud",
       "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\">"
       "<PolyData><Piece NumberOfPoints=\"3\"><Points><DataArray type=\"Float32\" "
       "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0</DataArray></Points>"
       "</Piece></PolyData></VTKFile>\n",
       3, 0, ""},
      {"vtk-verts-cell-data.vtk", "legacy polydata of vertex cells with cell data: a point cloud",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
       "0 0 0 1 0 0 0 1 0\nVERTICES 3 6\n1 0\n1 1\n1 2\nCELL_DATA 3\nSCALARS c int 1\n"
       "LOOKUP_TABLE default\n7 8 9\n",
       3, 0, "1 cell array was left out: a point cloud has no faces to carry them"},
      {"vtk-lines-and-faces.vtk", "legacy polydata: a triangle, a line, point and cell data",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
       "0 0 0 1 0 0 0 1 0\nLINES 1 3\n2 0 1\nPOLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\n"
       "SCALARS t float 1\nLOOKUP_TABLE default\n1 2 3\nCELL_DATA 2\nSCALARS c int 1\n"
       "LOOKUP_TABLE default\n7 8\n",
       3, 1, "1 line was left out: quatview shows surfaces and points"},
      {"vtk-fixed-width-types.vtk",
       "legacy 5.1 as meshio 7 writes it: `vtktypeint64` offsets, a `vtktypeint32` FIELD array",
       "# vtk DataFile Version 5.1\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 vtktypefloat64\n"
       "0 0 0 1 0 0 0 1 0\nPOLYGONS 2 3\nOFFSETS vtktypeint64\n0 3\n"
       "CONNECTIVITY vtktypeint64\n0 1 2\nCELL_DATA 1\nFIELD FieldData 1\n"
       "material 1 1 vtktypeint32\n7\n",
       3, 1, ""},
      {"vtk-bit-array.vtk", "legacy polydata with a point array of type `bit` and one of float",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
       "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\nSCALARS flags bit 1\n"
       "LOOKUP_TABLE default\n1 0 1\nSCALARS t float 1\nLOOKUP_TABLE default\n1 2 3\n",
       3, 1, "'flags' is not read (its data type 'bit' is not one quatview reads)"},
      {"vtk-strip.vtk", "legacy polydata: one triangle strip of 4 points",
       "# vtk DataFile Version 3.0\nx\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
       "0 0 0 1 0 0 0 1 0 1 1 0\nTRIANGLE_STRIPS 1 5\n4 0 1 2 3\n",
       4, 2, ""},
  };
}

std::string describeLoad(const qv::LoadedMesh& loaded) {
  std::string s = std::to_string(loaded.mesh->n_vertices()) +
                  (loaded.mesh->n_vertices() == 1 ? " vertex, " : " vertices, ") +
                  std::to_string(loaded.mesh->n_faces()) +
                  (loaded.mesh->n_faces() == 1 ? " face" : " faces");
  if (loaded.warnings.empty()) {
    return s + "; no warnings";
  }
  s += "; warnings: ";
  for (std::size_t i = 0; i < loaded.warnings.size(); ++i) {
    s += (i ? "; " : "") + loaded.warnings[i];
  }
  return s;
}

} // namespace qvtest
