// SPDX-License-Identifier: BSD-3-Clause
#include "VtkTestDatasets.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>

namespace qvtest {

void addTemperatureAndMat(vtkDataSet* d) {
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

vtkSmartPointer<vtkImageData> testImage(int nx, int ny, int nz) {
  auto d = vtkSmartPointer<vtkImageData>::New();
  d->SetDimensions(nx, ny, nz);
  d->SetSpacing(0.5, 1.0, 2.0);
  d->SetOrigin(1, 2, 3);
  addTemperatureAndMat(d);
  return d;
}

vtkSmartPointer<vtkStructuredGrid> testCurvilinear(int nx, int ny, int nz) {
  auto d = vtkSmartPointer<vtkStructuredGrid>::New();
  d->SetDimensions(nx, ny, nz);
  vtkNew<vtkPoints> pts;
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        pts->InsertNextPoint(i + 0.2 * j * j, j, k + 0.1 * i);
      }
    }
  }
  d->SetPoints(pts);
  addTemperatureAndMat(d);
  return d;
}

vtkSmartPointer<vtkRectilinearGrid> testRectilinear(const std::vector<double>& xs,
                                                    const std::vector<double>& ys,
                                                    const std::vector<double>& zs) {
  auto d = vtkSmartPointer<vtkRectilinearGrid>::New();
  d->SetDimensions(static_cast<int>(xs.size()), static_cast<int>(ys.size()),
                   static_cast<int>(zs.size()));
  vtkNew<vtkDoubleArray> x, y, z;
  for (double v : xs) {
    x->InsertNextValue(v);
  }
  for (double v : ys) {
    y->InsertNextValue(v);
  }
  for (double v : zs) {
    z->InsertNextValue(v);
  }
  d->SetXCoordinates(x);
  d->SetYCoordinates(y);
  d->SetZCoordinates(z);
  addTemperatureAndMat(d);
  return d;
}

} // namespace qvtest
