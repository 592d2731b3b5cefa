// SPDX-License-Identifier: BSD-3-Clause
// Structured datasets (issue 29): legacy STRUCTURED_POINTS, STRUCTURED_GRID
// and RECTILINEAR_GRID and XML .vti, .vts and .vtr load as their outer
// surface with their arrays, as VTK's own readers and
// vtkDataSetSurfaceFilter give it (ParaView's Extract Surface), in ASCII and
// binary, compressed or not, appended raw; headers that no data backs are
// refused before VTK allocates.
#include "MeshFiles.h"
#include "VtkReference.h"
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

// A point array "temperature" (x + 10 y + 100 z) and a cell array "mat".
void addArrays(vtkDataSet* d) {
  vtkNew<vtkDoubleArray> t;
  t->SetName("temperature");
  for (vtkIdType i = 0; i < d->GetNumberOfPoints(); ++i) {
    double p[3];
    d->GetPoint(i, p);
    t->InsertNextValue(p[0] + 10 * p[1] + 100 * p[2]);
  }
  d->GetPointData()->AddArray(t);
  vtkNew<vtkIntArray> mat;
  mat->SetName("mat");
  for (vtkIdType i = 0; i < d->GetNumberOfCells(); ++i) {
    mat->InsertNextValue(static_cast<int>(1 + i % 3));
  }
  d->GetCellData()->AddArray(mat);
}

vtkSmartPointer<vtkDataSet> image() {
  auto d = vtkSmartPointer<vtkImageData>::New();
  d->SetDimensions(4, 3, 3);
  d->SetSpacing(0.5, 1.0, 2.0);
  d->SetOrigin(1, 2, 3);
  addArrays(d);
  return d;
}

vtkSmartPointer<vtkDataSet> curvilinear() {
  auto d = vtkSmartPointer<vtkStructuredGrid>::New();
  d->SetDimensions(3, 4, 2);
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 4; ++j) {
      for (int i = 0; i < 3; ++i) {
        pts->InsertNextPoint(i + 0.2 * j * j, j, k + 0.1 * i);
      }
    }
  }
  d->SetPoints(pts);
  addArrays(d);
  return d;
}

vtkSmartPointer<vtkDataSet> rectilinear() {
  auto d = vtkSmartPointer<vtkRectilinearGrid>::New();
  d->SetDimensions(3, 2, 4);
  const double xs[] = {0, 1, 3}, ys[] = {0, 2}, zs[] = {0, 0.5, 1.5, 4};
  vtkNew<vtkDoubleArray> x, y, z;
  for (double v : xs)
    x->InsertNextValue(v);
  for (double v : ys)
    y->InsertNextValue(v);
  for (double v : zs)
    z->InsertNextValue(v);
  d->SetXCoordinates(x);
  d->SetYCoordinates(y);
  d->SetZCoordinates(z);
  addArrays(d);
  return d;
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
