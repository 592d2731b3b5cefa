// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the XML prechecks (VtkPrecheck.h, VtkPolyhedronCheck.h) share: the
// elements by name and the error they raise.
#include "meshio/formats/MeshFormatError.h"

#include <vtkXMLDataElement.h>

#include <cstring>
#include <string>

namespace qv {

[[noreturn]] inline void broken(const std::string& what) {
  throw MeshFormatError("VTK XML structure: " + what);
}

inline bool named(vtkXMLDataElement* e, const char* name) {
  return e != nullptr && e->GetName() != nullptr && std::strcmp(e->GetName(), name) == 0;
}

// The DataArray of `section` whose Name is `name`, or nullptr.
inline vtkXMLDataElement* arrayNamed(vtkXMLDataElement* section, const char* name) {
  for (int i = 0; section != nullptr && i < section->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* c = section->GetNestedElement(i);
    const char* n = named(c, "DataArray") ? c->GetAttribute("Name") : nullptr;
    if (n != nullptr && std::strcmp(n, name) == 0) {
      return c;
    }
  }
  return nullptr;
}

} // namespace qv
