// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Legacy VTK files (.vtk), read by quatview rather than vtkDataReader: VTK
// 9.1's legacy reader dereferences a null stream on a file that ends inside
// a cell section (libFuzzer found it in a second) and fills arrays that end
// early with whatever memory held. Polydata and unstructured grids, ASCII
// and binary (big-endian), the cell layouts of versions before and after
// 5.0, point and cell data (SCALARS, COLOR_SCALARS, VECTORS, NORMALS,
// TEXTURE_COORDINATES, TENSORS, FIELD arrays, ids) of the classic type names
// and of the fixed-width vtktype* names that VTK 9.1+ and meshio 7 write in
// 5.1 files, METADATA skipped. Every
// count is checked against the bytes left before anything is allocated.
// The result is VTK's data model, for the checks and the surface that the
// XML formats share.
#include <vtkSmartPointer.h>

#include <string>
#include <string_view>
#include <vector>

class vtkDataSet;

namespace qv {

// Throws MeshFormatError naming the section and the problem when the
// geometry cannot be read. An array that cannot be read (a data type or a
// shape quatview does not take) is skipped with a warning naming it and why,
// as ParaView drops it, and the rest of the file is read.
vtkSmartPointer<vtkDataSet> readLegacyVtk(std::string_view bytes, bool& binary,
                                          std::vector<std::string>& warnings);

} // namespace qv
