// SPDX-License-Identifier: BSD-3-Clause
#include "fields/FieldArray.h"

namespace qv {

const char* associationName(FieldAssociation association) {
  return association == FieldAssociation::Point ? "point" : "cell";
}

const FieldArray* findField(const FieldList& fields, std::string_view name) {
  for (const FieldArray& f : fields) {
    if (f.name == name) {
      return &f;
    }
  }
  return nullptr;
}

} // namespace qv
