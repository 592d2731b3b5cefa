#include "MeshValidator.h"

#include "ObjValidator.h"
#include "OffValidator.h"
#include "OmValidator.h"
#include "PlyValidator.h"
#include "StlValidator.h"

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
  throw MeshFormatError("has no validator for format '" + format + "'");
}

} // namespace qv
