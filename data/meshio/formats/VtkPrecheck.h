#pragma once
// Bounds checked before VTK's XML readers see a file: they allocate from
// NumberOfPoints and friends before reading a value, so a 100-byte file
// could ask for gigabytes. Every count is held to what the file's size can
// back: a byte per value uncompressed, zlib's largest ratio (1032) when a
// compressor is named. Legacy files are read by quatview itself
// (VtkLegacyReader.h), which bounds its counts as it goes.
#include <string_view>

namespace qv {

// Throws MeshFormatError naming the attribute and the bound.
void checkXmlVtkCounts(std::string_view bytes);

} // namespace qv
