// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Small VTK datasets with known arrays, for the tests that compare
// quatview's loads with VTK's own readers and for the fuzz seeds.
#include <vtkImageData.h>
#include <vtkRectilinearGrid.h>
#include <vtkSmartPointer.h>
#include <vtkStructuredGrid.h>

#include <vector>

namespace qvtest {

// A point array "temperature" (x + 10 y + 100 z) and a cell array "mat"
// (1, 2, 3, 1, ... by cell).
void addTemperatureAndMat(vtkDataSet* d);

// nx x ny x nz points, spacing (0.5, 1, 2) from (1, 2, 3), with the arrays.
vtkSmartPointer<vtkImageData> testImage(int nx, int ny, int nz);
// A sheared lattice: point (i, j, k) at (i + 0.2 j^2, j, k + 0.1 i), with the arrays.
vtkSmartPointer<vtkStructuredGrid> testCurvilinear(int nx, int ny, int nz);
// The given coordinates along each axis, with the arrays.
vtkSmartPointer<vtkRectilinearGrid> testRectilinear(const std::vector<double>& xs,
                                                    const std::vector<double>& ys,
                                                    const std::vector<double>& zs);

} // namespace qvtest
