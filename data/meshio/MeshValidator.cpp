#include "meshio/MeshValidator.h"

#include "meshio/formats/ObjValidator.h"
#include "meshio/formats/OffValidator.h"
#include "meshio/formats/OmValidator.h"
#include "meshio/formats/PlyValidator.h"
#include "meshio/formats/StlValidator.h"
#include "meshio/formats/VtkValidator.h"

namespace qv {

MeshFileScan validateMeshBytes(const std::string& format, std::string_view bytes) {
  if (format == "obj") {
    return validateObj(bytes);
  }
  if (format == "off") {
    return validateOff(bytes);
  }
  if (format == "ply") {
    return validatePly(bytes);
  }
  if (format == "stl") {
    return validateStl(bytes);
  }
  if (format == "om") {
    return validateOm(bytes);
  }
  if (format == "vtp" || format == "vtk" || format == "vtu") {
    return validateVtk(bytes, format);
  }
  throw MeshFormatError("has no validator for format '" + format + "'");
}

} // namespace qv
