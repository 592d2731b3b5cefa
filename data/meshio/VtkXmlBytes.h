// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A dataset as quatview writes VTK XML, whoever asks (saveMesh's .vtp and
// .vtu, the ParaView hand-off's grids): the writer of its type, appended
// data, zlib-compressed, as ParaView writes them.
#include <string>

class vtkDataObject;

namespace qv {

// The file's bytes; "" when VTK could not write it.
std::string vtkXmlBytes(vtkDataObject* data);
// The extension of its type: ".vtp", ".vtu", ".vti", ".vts" or ".vtr"
// (".vtu" for any other dataset, which the unstructured writer takes).
const char* vtkXmlExtension(vtkDataObject* data);

} // namespace qv
