// SPDX-License-Identifier: BSD-3-Clause
// Polyhedron cells (VTK type 42) in .vtu files (issue 29): their outer faces
// are drawn, as VTK's own reader and vtkDataSetSurfaceFilter give them, in
// every encoding VTK writes; a faces stream that lies is a clear error
// before VTK follows it (VTK 9.1 read past its array: SIGSEGV). Deeply
// nested XML is refused before VTK's recursive element tree overflows.
#include "MeshFiles.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"

#include <vtkCellArray.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <gtest/gtest.h>

namespace {

using qvtest::loadError;
using qvtest::TempDir;

// Two unit cubes side by side as polyhedra (12 points), and a tetrahedron
// apart from them (4 points): the outer surface is 10 quads and 4 triangles,
// closed, on all 16 points.
vtkSmartPointer<vtkUnstructuredGrid> cubesAndATet() {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  for (int x = 0; x <= 2; ++x) {
    for (int y = 0; y <= 1; ++y) {
      for (int z = 0; z <= 1; ++z) {
        points->InsertNextPoint(x, y, z);
      }
    }
  }
  const vtkIdType tet[4] = {points->InsertNextPoint(4, 0, 0), points->InsertNextPoint(5, 0, 0),
                            points->InsertNextPoint(4, 1, 0), points->InsertNextPoint(4, 0, 1)};
  grid->SetPoints(points);
  const auto id = [](int x, int y, int z) {
    return static_cast<vtkIdType>(x * 4 + y * 2 + z);
  };
  for (int x = 0; x < 2; ++x) {
    const vtkIdType f[6][4] = {{id(x, 0, 0), id(x, 1, 0), id(x, 1, 1), id(x, 0, 1)},
                               {id(x + 1, 0, 0), id(x + 1, 0, 1), id(x + 1, 1, 1), id(x + 1, 1, 0)},
                               {id(x, 0, 0), id(x, 0, 1), id(x + 1, 0, 1), id(x + 1, 0, 0)},
                               {id(x, 1, 0), id(x + 1, 1, 0), id(x + 1, 1, 1), id(x, 1, 1)},
                               {id(x, 0, 0), id(x + 1, 0, 0), id(x + 1, 1, 0), id(x, 1, 0)},
                               {id(x, 0, 1), id(x, 1, 1), id(x + 1, 1, 1), id(x + 1, 0, 1)}};
    vtkNew<vtkIdList> faces;
    for (const auto& face : f) {
      faces->InsertNextId(4);
      for (vtkIdType v : face) {
        faces->InsertNextId(v);
      }
    }
    const vtkIdType corners[8] = {id(x, 0, 0),     id(x, 1, 0),     id(x, 1, 1),
                                  id(x, 0, 1),     id(x + 1, 0, 0), id(x + 1, 1, 0),
                                  id(x + 1, 1, 1), id(x + 1, 0, 1)};
    grid->InsertNextCell(VTK_POLYHEDRON, 8, corners, 6, faces->GetPointer(0));
  }
  grid->InsertNextCell(VTK_TETRA, 4, tet);
  return grid;
}

// VTK's answer: its reader, then its surface filter.
vtkIdType vtkSurfaceCells(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  reader->SetFileName(path.c_str());
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(reader->GetOutputPort());
  surface->Update();
  return surface->GetOutput()->GetNumberOfPolys();
}

// A one-tetrahedron polyhedron .vtu in ASCII with the given faces stream.
std::string tetWithFaces(const std::string& faces, const std::string& faceOffsets) {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<UnstructuredGrid><Piece NumberOfPoints=\"4\" "
         "NumberOfCells=\"1\">\n<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" "
         "format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1</DataArray></Points>\n<Cells>\n"
         "<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">0 1 2 3</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">4</DataArray>\n"
         "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">42</DataArray>\n"
         "<DataArray type=\"Int64\" Name=\"faces\" format=\"ascii\">" +
         faces + "</DataArray>\n<DataArray type=\"Int64\" Name=\"faceoffsets\" format=\"ascii\">" +
         faceOffsets + "</DataArray>\n</Cells></Piece></UnstructuredGrid></VTKFile>\n";
}

} // namespace

TEST(VtuPolyhedra, OuterFacesAsVtksReaderGivesThemInEveryEncoding) {
  struct Mode {
    const char* name;
    int dataMode;
    bool compress;
  };
  const Mode modes[] = {{"ascii", vtkXMLWriter::Ascii, false},
                        {"binary", vtkXMLWriter::Binary, false},
                        {"binary-zlib", vtkXMLWriter::Binary, true},
                        {"appended-raw", vtkXMLWriter::Appended, false},
                        {"appended-zlib", vtkXMLWriter::Appended, true}};
  for (const Mode& m : modes) {
    SCOPED_TRACE(m.name);
    TempDir dir;
    const std::string path = dir.file(std::string(m.name) + ".vtu");
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputData(cubesAndATet());
    writer->SetFileName(path.c_str());
    writer->SetDataMode(m.dataMode);
    if (m.dataMode == vtkXMLWriter::Appended) {
      writer->SetEncodeAppendedData(0); // raw
    }
    if (!m.compress) {
      writer->SetCompressorTypeToNone();
    }
    ASSERT_EQ(writer->Write(), 1);
    const qv::LoadedMesh loaded = qv::loadMesh(path);
    EXPECT_EQ(vtkSurfaceCells(path), 14);
    EXPECT_EQ(static_cast<vtkIdType>(loaded.mesh->n_faces()), vtkSurfaceCells(path));
    EXPECT_EQ(loaded.mesh->n_vertices(), 16u) << "neighbouring polyhedra share their points";
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
  }
}

TEST(VtuPolyhedra, AFacesStreamThatLiesIsRefusedBeforeVtkFollowsIt) {
  const std::string good = "4 3 0 1 2 3 0 1 3 3 0 2 3 3 1 2 3";
  struct Case {
    const char* file;
    std::string faces, offsets, phrase;
  };
  const Case cases[] = {
      {"two-billion.vtu", "2000000000 3 0 1 2 3 0 1 3 3 0 2 3 3 1 2 3", "17",
       "polyhedron cell 0 declares 2000000000 faces, more than its 16 values"},
      {"one-face-too-many.vtu", "5 3 0 1 2 3 0 1 3 3 0 2 3 3 1 2 3", "17",
       "face 4 declares -1 points"},
      {"point-equal-to-count.vtu", "4 3 0 1 2 3 0 1 3 3 0 2 3 3 1 2 4", "17",
       "face 3 refers to point 4 of 4"},
      {"offset-past-the-end.vtu", good, "18", "faces stream holds fewer than the 18 values"},
      {"offset-short.vtu", good, "16", "face 3 declares 3 points, not 3 or more within"},
      {"no-offset.vtu", good, "-1", "has type 42 and faceoffset -1"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    TempDir dir;
    const std::string error = loadError(dir.write(c.file, tetWithFaces(c.faces, c.offsets)));
    EXPECT_NE(error.find(c.file), std::string::npos) << error;
    EXPECT_NE(error.find(c.phrase), std::string::npos) << error;
  }
  TempDir dir;
  const qv::LoadedMesh tet = qv::loadMesh(dir.write("good.vtu", tetWithFaces(good, "17")));
  EXPECT_EQ(tet.mesh->n_faces(), 4u);
}

TEST(VtuPolyhedra, DeepNestingIsRefusedBeforeVtkParsesIt) {
  TempDir dir;
  std::string deep = "<VTKFile type=\"UnstructuredGrid\">";
  for (int i = 0; i < 200000; ++i) {
    deep += "<a>";
  }
  for (int i = 0; i < 200000; ++i) {
    deep += "</a>";
  }
  deep += "</VTKFile>\n";
  const std::string error = loadError(dir.write("deep.vtu", deep));
  EXPECT_NE(error.find("its elements nest more than 256 deep"), std::string::npos) << error;
  // 256 deep is still parsed (and then refused for what it holds, not its depth).
  std::string ok = "<VTKFile type=\"UnstructuredGrid\">";
  for (int i = 0; i < 255; ++i) {
    ok += "<a attr='>'>";
  }
  for (int i = 0; i < 255; ++i) {
    ok += "</a>";
  }
  ok += "<!-- <b><b><b> --></VTKFile>\n";
  const std::string shallow = loadError(dir.write("shallow.vtu", ok));
  EXPECT_EQ(shallow.find("nest more than"), std::string::npos) << shallow;
}
