// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A tetrahedral block [-1, 1]^3 (10 x 10 x 10 voxels cut into tetrahedra by
// VTK) written as a .vtu, with a point array "temperature" = field(x, y, z)
// and a cell array "mat": 1 for cells with x < 0, 2 for the others. Link
// VTK::FiltersGeneral and VTK::IOXML.
#include <vtkCellData.h>
#include <vtkDataSetTriangleFilter.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <functional>
#include <stdexcept>
#include <string>

namespace qvtest {

inline void writeTetraBlock(const std::string& path,
                            const std::function<double(double, double, double)>& field) {
  vtkNew<vtkImageData> image;
  image->SetDimensions(11, 11, 11);
  image->SetOrigin(-1, -1, -1);
  image->SetSpacing(0.2, 0.2, 0.2);
  vtkNew<vtkDataSetTriangleFilter> tets;
  tets->SetInputData(image);
  tets->Update();
  vtkUnstructuredGrid* g = tets->GetOutput();
  vtkNew<vtkDoubleArray> t;
  t->SetName("temperature");
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) {
    double p[3];
    g->GetPoint(i, p);
    t->InsertNextValue(field(p[0], p[1], p[2]));
  }
  g->GetPointData()->AddArray(t);
  vtkNew<vtkIntArray> mat;
  mat->SetName("mat");
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    double b[6];
    g->GetCellBounds(c, b);
    mat->InsertNextValue(b[0] + b[1] < 0 ? 1 : 2);
  }
  g->GetCellData()->AddArray(mat);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(g);
  w->SetFileName(path.c_str());
  if (w->Write() != 1) {
    throw std::runtime_error(path + ": the test block could not be written");
  }
}

} // namespace qvtest
