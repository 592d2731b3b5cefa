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

// The <TYPE> element of a root that must be <VTKFile type="TYPE"> in a
// file of extension `ext`; throws naming what is missing.
inline vtkXMLDataElement* datasetElement(vtkXMLDataElement* root, const char* type,
                                         const std::string& ext) {
  const char* declared = root->GetAttribute("type");
  if (!named(root, "VTKFile") || declared == nullptr || std::strcmp(declared, type) != 0) {
    broken(std::string("the root must be <VTKFile type=\"") + type + "\"> in a ." + ext + " file");
  }
  vtkXMLDataElement* data = root->FindNestedElementWithName(type);
  if (data == nullptr) {
    broken(std::string("<VTKFile> holds no <") + type + ">");
  }
  return data;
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
