#include "meshio/formats/VtkPrecheck.h"

#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/TextScan.h"

#include <array>
#include <cstdint>
#include <string>

namespace qv {
void checkXmlVtkCounts(std::string_view bytes) {
  // zlib cannot expand data more than 1032 times; uncompressed data needs at
  // least a byte per value. A little slack for tiny files.
  const bool compressed = bytes.find("compressor=") != std::string_view::npos;
  const std::uint64_t limit =
      (compressed ? 1032 * static_cast<std::uint64_t>(bytes.size()) : bytes.size()) + 4096;
  static constexpr std::array<std::string_view, 9> kCounts{
      {"NumberOfPoints", "NumberOfCells", "NumberOfVerts", "NumberOfLines", "NumberOfStrips",
       "NumberOfPolys", "NumberOfTuples", "NumberOfComponents", "NumberOfPieces"}};
  for (std::string_view name : kCounts) {
    const std::string attribute = std::string(name) + "=";
    for (std::size_t at = bytes.find(attribute); at != std::string_view::npos;
         at = bytes.find(attribute, at + 1)) {
      std::size_t p = at + attribute.size();
      if (p >= bytes.size() || (bytes[p] != '"' && bytes[p] != '\'')) {
        continue;
      }
      const char quote = bytes[p++];
      const std::size_t end = bytes.find(quote, p);
      if (end == std::string_view::npos) {
        continue; // malformed XML: the parser refuses it
      }
      const std::string_view value = bytes.substr(p, std::min<std::size_t>(end - p, 32));
      long long n = 0;
      if (!parseInteger(value, n)) {
        continue;
      }
      const std::uint64_t cap = name == "NumberOfComponents" ? 4096 : limit;
      if (n < 0 || static_cast<std::uint64_t>(n) > cap) {
        throw MeshFormatError("VTK XML " + std::string(name) + "=\"" + printable(value) +
                              "\" is more than the file can hold (at most " + std::to_string(cap) +
                              ")");
      }
    }
  }
}

} // namespace qv
