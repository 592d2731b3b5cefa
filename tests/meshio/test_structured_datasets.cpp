// SPDX-License-Identifier: BSD-3-Clause
// Structured datasets (issue 29): legacy STRUCTURED_POINTS, STRUCTURED_GRID
// and RECTILINEAR_GRID and XML .vti, .vts and .vtr load as their outer
// surface with their arrays, as VTK's own readers and
// vtkDataSetSurfaceFilter give it (ParaView's Extract Surface), in ASCII and
// binary, compressed or not, appended raw; headers that no data backs are
// refused before VTK allocates.
#include "MeshFiles.h"
#include "VtkReference.h"
#include "VtkTestDatasets.h"
#include "fields/FieldStats.h"
#include "meshio/MeshLoader.h"

#include <vtkCellData.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDataSetWriter.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGenericDataObjectReader.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRectilinearGrid.h>
#include <vtkStructuredGrid.h>
#include <vtkXMLDataSetWriter.h>
#include <vtkXMLGenericDataObjectReader.h>

#include <cmath>
#include <gtest/gtest.h>
#include <tuple>

namespace {

using qvtest::loadError;
using qvtest::TempDir;

vtkSmartPointer<vtkDataSet> image() {
  return qvtest::testImage(4, 3, 3);
}

vtkSmartPointer<vtkDataSet> curvilinear() {
  return qvtest::testCurvilinear(3, 4, 2);
}

vtkSmartPointer<vtkDataSet> rectilinear() {
  return qvtest::testRectilinear({0, 1, 3}, {0, 2}, {0, 0.5, 1.5, 4});
}

// VTK's answer for a file: its reader, then the surface filter.
qvtest::MeshSummary vtkSurfaceOf(const std::string& path, bool legacy) {
  vtkNew<vtkDataSetSurfaceFilter> surface;
  if (legacy) {
    vtkNew<vtkGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface->SetInputData(reader->GetOutput());
  } else {
    vtkNew<vtkXMLGenericDataObjectReader> reader;
    reader->SetFileName(path.c_str());
    reader->Update();
    surface->SetInputData(reader->GetOutput());
  }
  surface->Update();
  return qvtest::summaryOf(surface->GetOutput());
}

void expectAsVtk(const std::string& path, bool legacy, const std::string& kind) {
  SCOPED_TRACE(path);
  const qv::LoadedMesh m = qv::loadMesh(path);
  const qvtest::MeshSummary ours = qvtest::summarize(m), vtk = vtkSurfaceOf(path, legacy);
  EXPECT_GT(vtk.polygons, 0u);
  EXPECT_EQ(ours.polygons, vtk.polygons);
  EXPECT_NEAR(ours.area, vtk.area, 1e-9 * vtk.area);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(ours.bounds[static_cast<std::size_t>(i)], vtk.bounds[static_cast<std::size_t>(i)],
                1e-6);
  }
  EXPECT_NE(m.formatDetail.find(kind), std::string::npos) << m.formatDetail;
  const qv::FieldArray* t = qv::findField(m.fields, "temperature");
  const qv::FieldArray* mat = qv::findField(m.fields, "mat");
  ASSERT_NE(t, nullptr);
  ASSERT_NE(mat, nullptr);
  EXPECT_EQ(mat->association, qv::FieldAssociation::Cell);
  EXPECT_EQ(qv::fieldRange(*mat).min, 1.0);
  EXPECT_EQ(qv::fieldRange(*mat).max, 3.0);
  EXPECT_TRUE(m.warnings.empty()) << m.warnings.front();
}

} // namespace

TEST(StructuredDatasets, LegacyFilesLoadAsVtksSurfaceAsciiAndBinary) {
  const std::pair<vtkSmartPointer<vtkDataSet>, const char*> kinds[] = {
      {image(), "structured points"},
      {curvilinear(), "structured grid"},
      {rectilinear(), "rectilinear grid"}};
  for (const auto& [data, kind] : kinds) {
    for (const bool binary : {false, true}) {
      TempDir dir;
      const std::string path = dir.file(std::string(binary ? "binary" : "ascii") + ".vtk");
      vtkNew<vtkDataSetWriter> writer;
      writer->SetInputData(data);
      writer->SetFileName(path.c_str());
      binary ? writer->SetFileTypeToBinary() : writer->SetFileTypeToASCII();
      ASSERT_EQ(writer->Write(), 1);
      expectAsVtk(path, true, kind);
    }
  }
}

TEST(StructuredDatasets, XmlFilesLoadAsVtksSurfaceInEveryEncoding) {
  const std::tuple<vtkSmartPointer<vtkDataSet>, const char*, const char*> kinds[] = {
      {image(), "image data", "vti"},
      {curvilinear(), "structured grid", "vts"},
      {rectilinear(), "rectilinear grid", "vtr"}};
  for (const auto& [data, kind, ext] : kinds) {
    for (const int mode : {vtkXMLWriter::Ascii, vtkXMLWriter::Binary, vtkXMLWriter::Appended}) {
      for (const bool compress : {false, true}) {
        TempDir dir;
        vtkNew<vtkXMLDataSetWriter> writer;
        writer->SetInputData(data);
        const std::string path = dir.file(std::string("grid.") + ext);
        writer->SetFileName(path.c_str());
        writer->SetDataMode(mode);
        writer->SetEncodeAppendedData(0);
        if (!compress) {
          writer->SetCompressorTypeToNone();
        }
        ASSERT_EQ(writer->Write(), 1);
        expectAsVtk(path, false, kind);
      }
    }
  }
}

// The hostile table (HostileCases.cpp, docs/reliability.md) holds the
// refusals: a header no data backs, counts that disagree with DIMENSIONS,
// extents outside the whole. An empty grid of a sensible size still loads.
TEST(StructuredDatasets, AnEmptyImageOfASensibleSizeLoadsItsOuterSurface) {
  TempDir dir;
  const qv::LoadedMesh m = qv::loadMesh(
      dir.write("empty.vtk", "# vtk DataFile Version 3.0\nx\nASCII\nDATASET STRUCTURED_POINTS\n"
                             "DIMENSIONS 3 3 3\nSPACING 1 1 1\nORIGIN 0 0 0\n"));
  EXPECT_EQ(m.mesh->n_faces(), 24u) << "ParaView's 24 outer quads of a 3x3x3 image";
}
