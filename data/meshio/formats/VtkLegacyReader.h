// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Legacy VTK files (.vtk), read by quatview rather than vtkDataReader: VTK
// 9.1's legacy reader dereferences a null stream on a file that ends inside
// a cell section (libFuzzer found it in a second) and fills arrays that end
// early with whatever memory held. Polydata and unstructured grids, ASCII
// and binary (big-endian), the cell layouts of versions before and after
// 5.0, point and cell data (SCALARS, COLOR_SCALARS, VECTORS, NORMALS,
// TEXTURE_COORDINATES, TENSORS, FIELD arrays, ids), METADATA skipped. Every
// count is checked against the bytes left before anything is allocated.
// The result is VTK's data model, for the checks and the surface that the
// XML formats share.
#include <vtkSmartPointer.h>

#include <string_view>

class vtkDataSet;

namespace qv {

// Throws MeshFormatError naming the section and the problem.
vtkSmartPointer<vtkDataSet> readLegacyVtk(std::string_view bytes, bool& binary);

} // namespace qv
