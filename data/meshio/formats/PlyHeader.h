// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The header of a PLY file, parsed with a bound: OpenMesh 9.0 loops forever on
// a header without end_header.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace qv {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyEncoding { Ascii, BinaryLittleEndian, BinaryBigEndian };

std::size_t plyTypeSize(PlyType type);
bool plyTypeIsInteger(PlyType type);
const char* plyTypeName(PlyType type);

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32; // the item type for lists
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  const PlyProperty* find(std::string_view name) const;
  int indexOf(std::string_view name) const; // -1 when absent
};

struct PlyHeader {
  static constexpr std::size_t kMaxHeaderBytes = 65536;
  PlyEncoding encoding = PlyEncoding::Ascii;
  std::vector<PlyElement> elements;
  std::size_t dataOffset = 0; // first byte after the end_header line
  const PlyElement* find(std::string_view name) const;
};

// Parses the header; throws MeshFormatError naming the problem.
PlyHeader parsePlyHeader(std::string_view bytes);

} // namespace qv
