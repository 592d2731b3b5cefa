// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Bounds checked before VTK's XML readers see a file: they allocate from
// NumberOfPoints and friends before reading a value, so a 100-byte file
// could ask for gigabytes. Every count is held to what the file's size can
// back: a byte per value uncompressed, zlib's largest ratio (1032) when a
// compressor is named. Legacy files are read by quatview itself
// (VtkLegacyReader.h), which bounds its counts as it goes.
#include <string>
#include <string_view>

namespace qv {

// Throws MeshFormatError naming the attribute and the bound.
void checkXmlVtkCounts(std::string_view bytes);

// VTK 9.1 frees a parsed element tree recursively: elements nested deeper
// than 256 (VTK's files nest a handful) are refused before its parser runs,
// as are DOCTYPEs and entities. Throws MeshFormatError.
void checkXmlNesting(std::string_view bytes);

// The structure VTK 9.1's XML readers take for granted (they crash without
// it, libFuzzer found): the root names the dataset type the extension says
// (`ext`: "vtp" or "vtu"), every Piece has its Points as one 3-component
// DataArray, and every cell section its connectivity and offsets (and a
// grid its types); every DataArray has a known type and format. Parsed with
// VTK's own XML parser (expat), which stops at appended data.
void checkXmlVtkStructure(std::string_view bytes, const std::string& ext);

} // namespace qv
