// SPDX-License-Identifier: BSD-3-Clause
// A file's arrays survive loading with their values (issue 15): PLY extra
// properties, VTK point and cell data in .vtp, legacy .vtk and .vtu files
// written by VTK's own writers, and quatview's .vtp writer read back.
#include "MeshFiles.h"
#include "TestShapes.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"
#include "meshio/MeshWriter.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <gtest/gtest.h>

namespace {
using qv::FieldAssociation;
using qvtest::loadError;
using qvtest::TempDir;

const qv::FieldArray& field(const qv::LoadedMesh& m, const std::string& name) {
  const qv::FieldArray* f = qv::findField(m.fields, name);
  if (f == nullptr) {
    throw std::runtime_error("no field " + name);
  }
  return *f;
}

bool hasWarning(const qv::LoadedMesh& m, const std::string& phrase) {
  for (const std::string& w : m.warnings) {
    if (w.find(phrase) != std::string::npos) {
      return true;
    }
  }
  return false;
}

// Two quads side by side, a triangle strip of two triangles and a line: 8
// points with a scalar "temperature", a 3-vector "velocity", and per cell an
// integer "region" (cells: line, quad, quad, strip, in VTK's order verts,
// lines, polys, strips).
vtkSmartPointer<vtkPolyData> sampleData() {
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  const double p[8][3] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0},
                          {1, 1, 0}, {2, 1, 0}, {0, 2, 0}, {1, 2, 0}};
  for (const auto& q : p) {
    points->InsertNextPoint(q);
  }
  pd->SetPoints(points);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType q1[4] = {0, 1, 4, 3}, q2[4] = {1, 2, 5, 4};
  polys->InsertNextCell(4, q1);
  polys->InsertNextCell(4, q2);
  pd->SetPolys(polys);
  auto strips = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType s[4] = {3, 4, 6, 7};
  strips->InsertNextCell(4, s);
  pd->SetStrips(strips);
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType l[2] = {0, 7};
  lines->InsertNextCell(2, l);
  pd->SetLines(lines);

  auto temperature = vtkSmartPointer<vtkFloatArray>::New();
  temperature->SetName("temperature");
  auto velocity = vtkSmartPointer<vtkDoubleArray>::New();
  velocity->SetName("velocity");
  velocity->SetNumberOfComponents(3);
  for (int i = 0; i < 8; ++i) {
    temperature->InsertNextValue(10.0f + 0.5f * static_cast<float>(i));
    velocity->InsertNextTuple3(i, -i, 0.25 * i);
  }
  pd->GetPointData()->AddArray(temperature);
  pd->GetPointData()->AddArray(velocity);
  auto region = vtkSmartPointer<vtkIntArray>::New();
  region->SetName("region");
  for (int v : {7, 1, 2, 3}) { // line, quad, quad, strip
    region->InsertNextValue(v);
  }
  pd->GetCellData()->AddArray(region);
  return pd;
}

void expectSampleFields(const qv::LoadedMesh& m) {
  EXPECT_EQ(m.mesh->n_vertices(), 8u);
  ASSERT_EQ(m.mesh->n_faces(), 4u); // two quads, the strip's two triangles
  EXPECT_EQ(m.mesh->valence(qv::PolyMesh::FaceHandle(0)), 4u);
  const qv::FieldArray& t = field(m, "temperature");
  EXPECT_EQ(t.association, FieldAssociation::Point);
  ASSERT_EQ(t.tuples(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_DOUBLE_EQ(t.at(static_cast<std::size_t>(i), 0), 10.0 + 0.5 * i);
  }
  const qv::FieldArray& v = field(m, "velocity");
  ASSERT_EQ(v.components, 3);
  EXPECT_DOUBLE_EQ(v.at(5, 0), 5.0);
  EXPECT_DOUBLE_EQ(v.at(5, 1), -5.0);
  EXPECT_DOUBLE_EQ(v.at(5, 2), 1.25);
  const qv::FieldArray& r = field(m, "region");
  EXPECT_EQ(r.association, FieldAssociation::Cell);
  ASSERT_EQ(r.tuples(), 4u);
  EXPECT_EQ(r.values, (std::vector<double>{1, 2, 3, 3})); // the strip's value on both halves
  EXPECT_TRUE(hasWarning(m, "1 line was left out: quatview shows surfaces"))
      << (m.warnings.empty() ? "" : m.warnings[0]);
}

TEST(MeshFields, VtpPointAndCellArraysRoundTrip) {
  TempDir dir;
  const std::string path = dir.file("sample.vtp");
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(sampleData());
  writer->SetFileName(path.c_str());
  ASSERT_EQ(writer->Write(), 1);
  const qv::LoadedMesh m = qv::loadMesh(path);
  EXPECT_EQ(m.format, "vtp");
  expectSampleFields(m);
}

TEST(MeshFields, LegacyVtkAsciiAndBinaryRoundTrip) {
  for (const bool binary : {false, true}) {
    TempDir dir;
    const std::string path = dir.file("sample.vtk");
    auto writer = vtkSmartPointer<vtkPolyDataWriter>::New();
    writer->SetInputData(sampleData());
    writer->SetFileName(path.c_str());
    binary ? writer->SetFileTypeToBinary() : writer->SetFileTypeToASCII();
    ASSERT_EQ(writer->Write(), 1);
    const qv::LoadedMesh m = qv::loadMesh(path);
    EXPECT_NE(m.formatDetail.find(binary ? "binary" : "ASCII"), std::string::npos)
        << m.formatDetail;
    expectSampleFields(m);
  }
}

// A unit cube of two hexahedra ([0,2]x[0,1]x[0,1]) with a point and a cell
// array: its outer surface is 10 quads, each carrying its hexahedron's value.
vtkSmartPointer<vtkUnstructuredGrid> twoHexes() {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int z = 0; z < 2; ++z) {
    for (int y = 0; y < 2; ++y) {
      for (int x = 0; x < 3; ++x) {
        points->InsertNextPoint(x, y, z);
      }
    }
  }
  grid->SetPoints(points);
  auto id = [](int x, int y, int z) {
    return static_cast<vtkIdType>(x + 3 * y + 6 * z);
  };
  for (int h = 0; h < 2; ++h) {
    const vtkIdType c[8] = {id(h, 0, 0), id(h + 1, 0, 0), id(h + 1, 1, 0), id(h, 1, 0),
                            id(h, 0, 1), id(h + 1, 0, 1), id(h + 1, 1, 1), id(h, 1, 1)};
    grid->InsertNextCell(VTK_HEXAHEDRON, 8, c);
  }
  auto height = vtkSmartPointer<vtkDoubleArray>::New();
  height->SetName("height");
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    height->InsertNextValue(points->GetPoint(i)[2] * 3.0 + points->GetPoint(i)[0]);
  }
  grid->GetPointData()->AddArray(height);
  auto material = vtkSmartPointer<vtkIntArray>::New();
  material->SetName("material");
  material->InsertNextValue(4);
  material->InsertNextValue(9);
  grid->GetCellData()->AddArray(material);
  return grid;
}

void expectHexSurface(const qv::LoadedMesh& m) {
  ASSERT_EQ(m.mesh->n_faces(), 10u);
  const qv::FieldArray& material = field(m, "material");
  ASSERT_EQ(material.tuples(), 10u);
  int fours = 0, nines = 0;
  for (std::size_t f = 0; f < 10; ++f) {
    // Each face lies on the side of the hexahedron whose value it has.
    double cx = 0;
    int n = 0;
    for (const auto vh : m.mesh->fv_range(qv::PolyMesh::FaceHandle(static_cast<int>(f)))) {
      cx += m.mesh->point(vh)[0];
      ++n;
    }
    cx /= n;
    EXPECT_EQ(material.at(f, 0), cx < 1.0 ? 4.0 : 9.0) << f;
    (material.at(f, 0) == 4.0 ? fours : nines) += 1;
  }
  EXPECT_EQ(fours, 5);
  EXPECT_EQ(nines, 5);
  const qv::FieldArray& height = field(m, "height");
  for (const auto vh : m.mesh->vertices()) {
    const auto& p = m.mesh->point(vh);
    EXPECT_DOUBLE_EQ(height.at(static_cast<std::size_t>(vh.idx()), 0), p[2] * 3.0 + p[0]);
  }
}

TEST(MeshFields, UnstructuredGridsGiveTheirOuterSurface) {
  TempDir dir;
  const std::string vtu = dir.file("hexes.vtu");
  auto xml = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  xml->SetInputData(twoHexes());
  xml->SetFileName(vtu.c_str());
  ASSERT_EQ(xml->Write(), 1);
  const qv::LoadedMesh a = qv::loadMesh(vtu);
  EXPECT_NE(a.formatDetail.find("outer surface"), std::string::npos);
  expectHexSurface(a);

  const std::string vtk = dir.file("hexes.vtk");
  auto legacy = vtkSmartPointer<vtkUnstructuredGridWriter>::New();
  legacy->SetInputData(twoHexes());
  legacy->SetFileName(vtk.c_str());
  ASSERT_EQ(legacy->Write(), 1);
  expectHexSurface(qv::loadMesh(vtk));
}

TEST(MeshFields, PlyExtraPropertiesBecomeArrays) {
  TempDir dir;
  const std::string path =
      dir.write("q.ply", "ply\nformat ascii 1.0\n"
                         "element vertex 4\nproperty float x\nproperty float y\n"
                         "property float z\nproperty float quality\n"
                         "property uchar confidence\n"
                         "element face 2\nproperty list uchar int vertex_indices\n"
                         "property float intensity\nend_header\n"
                         "0 0 0 0.5 10\n1 0 0 1.5 20\n1 1 0 nan 30\n0 1 0 -2 40\n"
                         "3 0 1 2 0.25\n3 0 2 3 0.75\n");
  const qv::LoadedMesh m = qv::loadMesh(path);
  const qv::FieldArray& q = field(m, "quality");
  ASSERT_EQ(q.tuples(), 4u);
  EXPECT_DOUBLE_EQ(q.at(0, 0), 0.5);
  EXPECT_TRUE(std::isnan(q.at(2, 0))); // kept as NaN: coloured apart
  EXPECT_DOUBLE_EQ(q.at(3, 0), -2.0);
  EXPECT_EQ(field(m, "confidence").values, (std::vector<double>{10, 20, 30, 40}));
  const qv::FieldArray& in = field(m, "intensity");
  EXPECT_EQ(in.association, FieldAssociation::Cell);
  EXPECT_EQ(in.values, (std::vector<double>{0.25, 0.75}));
}

TEST(MeshFields, PlyFaceValuesSkipDroppedFaces) {
  TempDir dir;
  // Face 1 repeats a corner (dropped by every reader): its value goes too.
  const std::string path =
      dir.write("d.ply", "ply\nformat ascii 1.0\n"
                         "element vertex 4\nproperty float x\nproperty float y\n"
                         "property float z\n"
                         "element face 3\nproperty list uchar int vertex_indices\n"
                         "property int tag\nend_header\n"
                         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                         "3 0 1 2 5\n3 0 0 2 6\n3 0 2 3 7\n");
  const qv::LoadedMesh m = qv::loadMesh(path);
  ASSERT_EQ(m.mesh->n_faces(), 2u);
  EXPECT_EQ(field(m, "tag").values, (std::vector<double>{5, 7}));
}

TEST(MeshFields, SavedVtpKeepsTheArrays) {
  TempDir dir;
  const std::string in = dir.file("in.vtp");
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(sampleData());
  writer->SetFileName(in.c_str());
  ASSERT_EQ(writer->Write(), 1);
  const qv::LoadedMesh m = qv::loadMesh(in);
  const std::string out = dir.file("out.vtp");
  qv::saveMesh(*m.mesh, out, {}, m.fields);
  const qv::LoadedMesh back = qv::loadMesh(out);
  ASSERT_EQ(back.fields.size(), m.fields.size());
  for (std::size_t i = 0; i < m.fields.size(); ++i) {
    EXPECT_EQ(back.fields[i].name, m.fields[i].name);
    EXPECT_EQ(back.fields[i].association, m.fields[i].association);
    EXPECT_EQ(back.fields[i].components, m.fields[i].components);
    EXPECT_EQ(back.fields[i].values, m.fields[i].values);
  }
  EXPECT_EQ(back.mesh->n_faces(), m.mesh->n_faces());
}

TEST(MeshFields, BadVtkFilesAreRefusedWithTheirProblem) {
  TempDir dir;
  const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\n";
  struct Case {
    std::string name, bytes, phrase;
  };
  const std::vector<Case> cases = {
      {"huge.vtk", head + "POINTS 900000000 float\n0 0 0\n",
       "POINTS declares 900000000, more than its"},
      {"range.vtk", head + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 7\n",
       "refers to point 7"},
      {"lines.vtk", head + "POINTS 3 float\n0 0 0 1 0 0 0 1 0\nLINES 1 3\n2 0 1\n",
       "has no surface, only 1 line"},
      {"notvtk.vtk", "hello\n", "not a legacy VTK file"},
      {"negative.vtk", head + "POINTS -5 float\n", "POINTS has an invalid count '-5'"},
      {"huge.vtp",
       "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"99999999999\" "
       "NumberOfPolys=\"1\"></Piece></PolyData></VTKFile>",
       "NumberOfPoints"},
      {"garbage.vtp", "<VTKFile type=\"PolyData\"><PolyData>", "the XML does not parse"},
  };
  for (const Case& c : cases) {
    const std::string path = dir.write(c.name, c.bytes);
    const std::string error = loadError(path);
    EXPECT_NE(error.find(c.name), std::string::npos) << error;
    EXPECT_NE(error.find(c.phrase), std::string::npos) << c.name << ": " << error;
  }
}

TEST(MeshFields, MismatchedArrayLengthsAreRefused) {
  TempDir dir;
  const std::string path = dir.file("short.vtp");
  vtkSmartPointer<vtkPolyData> pd = sampleData();
  auto shortArray = vtkSmartPointer<vtkFloatArray>::New();
  shortArray->SetName("short");
  shortArray->InsertNextValue(1.0f);
  pd->GetPointData()->AddArray(shortArray);
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  writer->SetInputData(pd);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToAscii();
  ASSERT_EQ(writer->Write(), 1);
  const std::string error = loadError(path);
  EXPECT_NE(error.find("short.vtp"), std::string::npos) << error;
  EXPECT_NE(error.find("short"), std::string::npos) << error;
}

} // namespace
