// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An array of values on a mesh's surface (issue 15): one tuple per vertex
// (point data, interpolated across faces when drawn) or per face (cell data,
// drawn flat). Whatever type the file stored, values are doubles here: a
// field's range and mean are what a scientist compares, and they must not
// round. Standard library only, so sessions and tests use it without a mesh.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace qv {

enum class FieldAssociation { Point, Cell };

// "point" / "cell", as --info and the session file write them.
const char* associationName(FieldAssociation association);

struct FieldArray {
  std::string name;
  FieldAssociation association = FieldAssociation::Point;
  int components = 1;
  std::vector<double> values; // tuples back to back

  std::size_t tuples() const {
    return components > 0 ? values.size() / static_cast<std::size_t>(components) : 0;
  }
  double at(std::size_t tuple, int component) const {
    return values[tuple * static_cast<std::size_t>(components) +
                  static_cast<std::size_t>(component)];
  }
};

// A mesh's arrays, in the order the file (or the computation) made them.
using FieldList = std::vector<FieldArray>;

// The array of that name (exact match), or null.
const FieldArray* findField(const FieldList& fields, std::string_view name);

} // namespace qv
