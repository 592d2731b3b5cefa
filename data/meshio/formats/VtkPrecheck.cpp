// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/VtkPrecheck.h"

#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/TextScan.h"
#include "meshio/formats/VtkMessageCapture.h"
#include "meshio/formats/VtkPolyhedronCheck.h"
#include "meshio/formats/VtkXmlElements.h"

#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace qv {
namespace {
// The values a file of `size` bytes can hold: zlib cannot expand data more
// than 1032 times; uncompressed data needs at least a byte per value. A
// little slack for tiny files.
std::uint64_t valueLimit(std::size_t size, bool compressed) {
  return (compressed ? 1032 * static_cast<std::uint64_t>(size) : size) + 4096;
}
} // namespace

void checkXmlVtkCounts(std::string_view bytes) {
  const std::uint64_t limit =
      valueLimit(bytes.size(), bytes.find("compressor=") != std::string_view::npos);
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

namespace {

void checkDataArray(vtkXMLDataElement* a, const std::string& where) {
  static constexpr std::array<const char*, 11> kTypes = {"Int8",    "UInt8",   "Int16", "UInt16",
                                                         "Int32",   "UInt32",  "Int64", "UInt64",
                                                         "Float32", "Float64", "String"};
  const char* type = a->GetAttribute("type");
  bool known = false;
  for (const char* t : kTypes) {
    known = known || (type != nullptr && std::strcmp(type, t) == 0);
  }
  if (!known) {
    broken(where + " has a DataArray of type " + quoted(type ? type : "(none)"));
  }
  const char* format = a->GetAttribute("format");
  if (format != nullptr && std::strcmp(format, "ascii") != 0 &&
      std::strcmp(format, "binary") != 0 && std::strcmp(format, "appended") != 0) {
    broken(where + " has a DataArray of format " + quoted(format));
  }
  if (format != nullptr && std::strcmp(format, "appended") == 0 &&
      a->GetAttribute("offset") == nullptr) {
    broken(where + " has an appended DataArray without an offset");
  }
}

// Every DataArray below `e` (any depth) checked; returns how many.
int checkArrays(vtkXMLDataElement* e, const std::string& where) {
  int n = 0;
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* c = e->GetNestedElement(i);
    if (named(c, "DataArray")) {
      checkDataArray(c, where);
      ++n;
    } else if (c != nullptr) {
      n += checkArrays(c, where);
    }
  }
  return n;
}

// DataArray elements anywhere below `e`.
int countArrays(vtkXMLDataElement* e) {
  int n = 0;
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* c = e->GetNestedElement(i);
    n += named(c, "DataArray") ? 1 : (c != nullptr ? countArrays(c) : 0);
  }
  return n;
}

long long countAttribute(vtkXMLDataElement* e, const char* name) {
  const char* v = e->GetAttribute(name);
  long long n = 0;
  if (v == nullptr) {
    return 0;
  }
  if (!parseInteger(v, n) || n < 0) {
    broken(std::string("Piece ") + name + "=" + quoted(v) + " is not a count");
  }
  return n;
}

void checkCellSection(vtkXMLDataElement* piece, const char* section, long long count, bool types) {
  if (count == 0) {
    return;
  }
  vtkXMLDataElement* s = piece->FindNestedElementWithName(section);
  if (s == nullptr) {
    broken(std::string("a Piece with cells has no <") + section + ">");
  }
  for (const char* name : {"connectivity", "offsets", types ? "types" : nullptr}) {
    if (name != nullptr && arrayNamed(s, name) == nullptr) {
      broken(std::string("<") + section + "> has no DataArray named " + quoted(name));
    }
  }
}

// Compressed data starts with a header of words: the number of blocks, the
// block size, the last block's size, then one size per block. VTK reserves
// the block list from the first word before reading it (libFuzzer made it
// ask for 14 GB): that word must leave the list room in the file.
struct HeaderReader {
  std::string_view bytes;
  std::size_t wordSize = 4;
  bool bigEndian = false;

  std::uint64_t word(const unsigned char* p) const {
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < wordSize; ++i) {
      const std::size_t k = bigEndian ? i : wordSize - 1 - i;
      v = (v << 8) | p[k];
    }
    return v;
  }
  // `count` words at `pos`, raw or base64 (after blanks); false when the
  // data ends first or is not base64. Raw data starts at `pos` exactly: its
  // first byte may be 0x20 (a size of 800 is 20 03 00 00), and skipping it
  // as a blank refused VTK's own files.
  bool words(std::string_view src, std::size_t pos, bool base64, std::size_t count,
             std::vector<std::uint64_t>& out) const {
    while (base64 && pos < src.size() &&
           (src[pos] == ' ' || src[pos] == '\n' || src[pos] == '\r' || src[pos] == '\t')) {
      ++pos;
    }
    const std::size_t need = count * wordSize;
    std::vector<unsigned char> raw;
    raw.reserve(need);
    if (!base64) {
      if (pos + need > src.size()) {
        return false;
      }
      raw.assign(src.begin() + static_cast<std::ptrdiff_t>(pos),
                 src.begin() + static_cast<std::ptrdiff_t>(pos + need));
    } else {
      std::uint64_t acc = 0;
      int bits = 0;
      for (std::size_t k = pos; k < src.size() && raw.size() < need; ++k) {
        const char c = src[k];
        const int v = c >= 'A' && c <= 'Z'   ? c - 'A'
                      : c >= 'a' && c <= 'z' ? c - 'a' + 26
                      : c >= '0' && c <= '9' ? c - '0' + 52
                      : c == '+'             ? 62
                      : c == '/'             ? 63
                                             : -1;
        if (v < 0) {
          return false;
        }
        acc = ((acc << 6) | static_cast<std::uint64_t>(v)) & 0xffffffu;
        bits += 6;
        if (bits >= 8) {
          bits -= 8;
          raw.push_back(static_cast<unsigned char>((acc >> bits) & 0xffu));
        }
      }
      if (raw.size() < need) {
        return false;
      }
    }
    out.clear();
    for (std::size_t w = 0; w < count; ++w) {
      out.push_back(word(raw.data() + w * wordSize));
    }
    return true;
  }
};

// Where each <DataArray ...> tag's content starts, in document order, in
// the XML before any appended data (VTK's parser keeps no inline text).
std::vector<std::size_t> inlineStarts(std::string_view xml) {
  std::vector<std::size_t> starts;
  for (std::size_t at = xml.find("<DataArray"); at != std::string_view::npos;
       at = xml.find("<DataArray", at + 1)) {
    const std::size_t end = xml.find('>', at);
    starts.push_back(end == std::string_view::npos ? xml.size() : end + 1);
  }
  return starts;
}

// The bytes a binary DataArray's data can have after a header of `header`
// bytes at `pos`: raw, the rest of the file; base64, three bytes for every
// four characters left (an upper bound: the characters include the XML that
// follows). A truncated file, or a size word that lies, claims more.
std::uint64_t bytesLeft(std::size_t size, std::int64_t pos, std::size_t header, bool base64) {
  const auto at = static_cast<std::uint64_t>(pos);
  if (base64) {
    const std::uint64_t chars = size > at ? size - at : 0;
    const std::uint64_t decoded = chars / 4 * 3 + 3;
    return decoded > header ? decoded - header : 0;
  }
  return size > at + header ? size - at - header : 0;
}

void checkCompressedHeaders(vtkXMLDataElement* e, const HeaderReader& h, std::int64_t appended,
                            bool appendedBase64, const std::vector<std::size_t>& inlineAt,
                            std::size_t& arrayIndex, bool compressed) {
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* c = e->GetNestedElement(i);
    if (c == nullptr) {
      continue;
    }
    if (!named(c, "DataArray")) {
      checkCompressedHeaders(c, h, appended, appendedBase64, inlineAt, arrayIndex, compressed);
      continue;
    }
    const std::size_t k = arrayIndex++;
    const char* format = c->GetAttribute("format");
    std::int64_t pos = -1;
    bool base64 = true;
    const std::string_view src = h.bytes;
    // As VTK 9.1's reader decides (vtkXMLReader::ReadArrayValues): an
    // offset means appended data whatever the format says, and anything
    // but "ascii" inline is binary. (fuzz_vti: an array whose format
    // attribute was mangled, with an offset, was read as appended data
    // unchecked and asked for 2 GB.)
    const bool ascii = format != nullptr && std::strcmp(format, "ascii") == 0;
    if (c->GetAttribute("offset") == nullptr && !ascii) {
      pos = static_cast<std::int64_t>(inlineAt[k]);
    } else if (c->GetAttribute("offset") != nullptr) {
      long long offset = 0;
      if (appended < 0 || !parseInteger(c->GetAttribute("offset"), offset) || offset < 0 ||
          offset > static_cast<long long>(src.size())) {
        broken("an appended DataArray has no appended data at its offset");
      }
      pos = appended + offset;
      base64 = appendedBase64;
    }
    if (pos < 0) {
      continue; // ascii: no header
    }
    std::vector<std::uint64_t> head;
    if (!compressed) {
      // One word: the data's size in bytes, which the file must hold.
      if (static_cast<std::uint64_t>(pos) > src.size() ||
          !h.words(src, static_cast<std::size_t>(pos), base64, 1, head)) {
        broken("a binary DataArray's size lies past the end of the file");
      }
      const std::uint64_t left = bytesLeft(src.size(), pos, h.wordSize, base64);
      if (head[0] > left) {
        broken("a binary DataArray claims " + std::to_string(head[0]) + " bytes, more than the " +
               std::to_string(left) + " left in the file after its size");
      }
      continue;
    }
    // The header: blocks, block size, last block's size, then each block's
    // compressed size. VTK allocates from every one of them before reading.
    if (static_cast<std::uint64_t>(pos) > src.size() ||
        !h.words(src, static_cast<std::size_t>(pos), base64, 3, head)) {
      broken("a compressed DataArray's header lies past the end of the file");
    }
    const std::uint64_t blocks = head[0];
    if (blocks > h.bytes.size() / h.wordSize) {
      broken("a compressed DataArray's header lists " + std::to_string(blocks) +
             " blocks, more than the file can hold");
    }
    // zlib expands at most 1032 times: a block no file of this size holds.
    const std::uint64_t expanded = 1032 * static_cast<std::uint64_t>(h.bytes.size()) + 65536;
    if (head[1] > expanded || head[2] > expanded) {
      broken("a compressed DataArray's blocks of " + std::to_string(std::max(head[1], head[2])) +
             " bytes are more than the file could expand to");
    }
    if (!h.words(src, static_cast<std::size_t>(pos), base64, 3 + blocks, head)) {
      broken("a compressed DataArray's block list runs past the end of the file");
    }
    // The blocks follow the header: together they must fit in what is left.
    const std::uint64_t left = bytesLeft(src.size(), pos, h.wordSize * (3 + blocks), base64);
    std::uint64_t total = 0;
    for (std::size_t b = 3; b < head.size(); ++b) {
      total += std::min<std::uint64_t>(head[b], left + 1); // no overflow
      if (total > left) {
        broken("a compressed DataArray's block " + std::to_string(b - 3) + " claims " +
               std::to_string(head[b]) + " bytes, more than the " + std::to_string(left) +
               " left in the file after its header");
      }
    }
  }
}

} // namespace

// 200,000 nested elements overflowed the stack (libFuzzer). Counted on the
// text before VTK's parser runs, up to the appended data (raw bytes may hold
// any '<').
void checkXmlNesting(std::string_view xml) {
  constexpr int kMaxDepth = 256;
  int depth = 0;
  for (std::size_t p = xml.find('<'); p != std::string_view::npos; p = xml.find('<', p)) {
    const std::string_view at = xml.substr(p);
    std::size_t end = std::string_view::npos;
    if (at.substr(0, 13) == "<AppendedData") {
      return;
    } else if (at.substr(0, 9) == "<!DOCTYPE" || at.substr(0, 8) == "<!ENTITY") {
      // Declared entities expand into elements this count never sees; no
      // VTK file declares any.
      broken("it declares a DOCTYPE or entities, which VTK files do not");
    } else if (at.substr(0, 4) == "<!--") {
      end = xml.find("-->", p + 4);
    } else if (at.substr(0, 9) == "<![CDATA[") {
      end = xml.find("]]>", p + 9);
    } else if (at.size() > 1 && (at[1] == '?' || at[1] == '!' || at[1] == '/')) {
      depth -= at[1] == '/' ? 1 : 0;
      end = xml.find('>', p);
    } else {
      char quote = 0; // a start tag ends at the first '>' outside a quoted value
      for (std::size_t q = p + 1; q < xml.size() && end == std::string_view::npos; ++q) {
        const char c = xml[q];
        quote = quote ? (c == quote ? 0 : quote) : (c == '"' || c == '\'' ? c : 0);
        if (!quote && c == '>') {
          end = q;
        }
      }
      if (end != std::string_view::npos && xml[end - 1] != '/' && ++depth > kMaxDepth) {
        broken("its elements nest more than " + std::to_string(kMaxDepth) +
               " deep (VTK's reader would run out of stack)");
      }
    }
    if (end == std::string_view::npos) {
      return; // unterminated: the parser refuses it
    }
    p = end + 1;
  }
}

namespace {

// An Extent or WholeExtent: "x0 x1 y0 y1 z0 z1", each pair in order.
std::array<long long, 6> extentOf(vtkXMLDataElement* e, const char* name,
                                  const std::string& where) {
  const char* text = e->GetAttribute(name);
  if (text == nullptr) {
    broken(where + " has no " + name);
  }
  std::array<long long, 6> x{};
  std::istringstream in(text);
  for (long long& v : x) {
    std::string word;
    if (!(in >> word) || !parseInteger(word, v) || v < -(1LL << 31) || v > (1LL << 31)) {
      broken(where + " " + name + "=" + quoted(text) + " is not six whole numbers");
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (x[2 * a] > x[2 * a + 1]) {
      broken(where + " " + name + "=" + quoted(text) + " runs backwards");
    }
  }
  return x;
}

// The components of every DataArray in the `section`s below `e` (PointData,
// CellData), summed: what VTK allocates per point or cell.
double componentsIn(vtkXMLDataElement* e, const char* section, bool inside = false) {
  double total = 0;
  for (int i = 0; i < e->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* c = e->GetNestedElement(i);
    if (c == nullptr) {
      continue;
    }
    if (named(c, "DataArray")) {
      long long k = 1;
      const char* comps = c->GetAttribute("NumberOfComponents");
      total += inside ? static_cast<double>(comps && parseInteger(comps, k) && k > 0 ? k : 1) : 0;
    } else {
      total += componentsIn(c, section, inside || named(c, section));
    }
  }
  return total;
}

// ImageData, StructuredGrid, RectilinearGrid: VTK's readers allocate every
// point and cell array over the WholeExtent before reading a value, so the
// extent is held to what the file's arrays can fill (a byte a value, zlib's
// 1032 compressed); a grid without arrays (VTK still makes its outer
// surface) to 16 faces per byte. Pieces lie inside the whole extent, and
// their points (structured) or coordinates (rectilinear) are there.
int checkLattice(vtkXMLDataElement* data, const std::string& ext, std::uint64_t limit,
                 std::size_t fileBytes) {
  const std::array<long long, 6> whole =
      extentOf(data, "WholeExtent", std::string("<") + data->GetName() + ">");
  double points = 1, cells = 1;
  double n[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = static_cast<double>(whole[2 * a + 1] - whole[2 * a] + 1);
    points *= n[a];
    cells *= std::max(n[a] - 1, 1.0);
  }
  const double faces = 2 * (n[0] * n[1] + n[1] * n[2] + n[0] * n[2]);
  // Values: every component of every point and cell array (a structured
  // grid's points too), each at least a byte of the (expanded) file.
  const double values = points * (componentsIn(data, "PointData") + (ext == "vts" ? 3 : 0)) +
                        cells * componentsIn(data, "CellData");
  const std::string extent =
      std::string("WholeExtent=") + quoted(data->GetAttribute("WholeExtent"));
  if (values > static_cast<double>(limit)) {
    broken(extent + " makes " + std::to_string(static_cast<long long>(points)) +
           " points whose arrays need " + std::to_string(static_cast<long long>(values)) +
           " values, more than the file can hold (at most " + std::to_string(limit) + ")");
  }
  // The surface VTK makes even of a grid with no arrays: 16 faces a byte of
  // the file as it is (there is nothing to decompress).
  const double room = 16.0 * (static_cast<double>(fileBytes) + 4096.0);
  if (faces > room) {
    broken(extent + "'s outer surface alone would be " +
           std::to_string(static_cast<long long>(faces)) + " faces, more than its " +
           std::to_string(fileBytes) + " bytes can stand for");
  }
  int pieces = 0;
  for (int i = 0; i < data->GetNumberOfNestedElements(); ++i) {
    vtkXMLDataElement* piece = data->GetNestedElement(i);
    if (!named(piece, "Piece")) {
      continue;
    }
    const std::string where = "Piece " + std::to_string(pieces++);
    checkArrays(piece, where);
    const std::array<long long, 6> x = extentOf(piece, "Extent", where);
    for (int a = 0; a < 3; ++a) {
      if (x[2 * a] < whole[2 * a] || x[2 * a + 1] > whole[2 * a + 1]) {
        broken(where + " Extent=" + quoted(piece->GetAttribute("Extent")) +
               " lies outside the WholeExtent");
      }
    }
    if (ext == "vts") {
      vtkXMLDataElement* p = piece->FindNestedElementWithName("Points");
      vtkXMLDataElement* array = p != nullptr ? p->FindNestedElementWithName("DataArray") : nullptr;
      const char* comps = array != nullptr ? array->GetAttribute("NumberOfComponents") : nullptr;
      if (comps == nullptr || std::strcmp(comps, "3") != 0) {
        broken(where + ": its <Points> must hold one DataArray with NumberOfComponents=\"3\"");
      }
    } else if (ext == "vtr") {
      vtkXMLDataElement* coords = piece->FindNestedElementWithName("Coordinates");
      if (coords == nullptr || countArrays(coords) != 3) {
        broken(where + ": its <Coordinates> must hold three DataArrays (x, y and z)");
      }
    }
  }
  return pieces;
}

} // namespace

void checkXmlVtkStructure(std::string_view bytes, const std::string& ext) {
  checkXmlNesting(bytes);
  VtkMessageCapture messages; // the parser's complaints become the message
  auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
  messages.watch(parser);
  std::istringstream in{std::string(bytes)};
  parser->SetStream(&in);
  if (parser->Parse() == 0 || parser->GetRootElement() == nullptr) {
    broken("the XML does not parse" + (messages.failed() ? ": " + messages.error() : ""));
  }
  vtkXMLDataElement* root = parser->GetRootElement();
  const bool lattice = ext == "vti" || ext == "vts" || ext == "vtr";
  const char* type = ext == "vtp"   ? "PolyData"
                     : ext == "vti" ? "ImageData"
                     : ext == "vts" ? "StructuredGrid"
                     : ext == "vtr" ? "RectilinearGrid"
                                    : "UnstructuredGrid";
  vtkXMLDataElement* data = datasetElement(root, type, ext);
  int pieces = 0;
  if (lattice) {
    const char* compressorName = root->GetAttribute("compressor");
    const bool compressed = compressorName != nullptr && compressorName[0] != '\0';
    pieces = checkLattice(data, ext, valueLimit(bytes.size(), compressed), bytes.size());
  }
  for (int i = 0; i < data->GetNumberOfNestedElements() && !lattice; ++i) {
    vtkXMLDataElement* piece = data->GetNestedElement(i);
    if (!named(piece, "Piece")) {
      continue;
    }
    ++pieces;
    const std::string where = "Piece " + std::to_string(pieces - 1);
    checkArrays(piece, where);
    if (countAttribute(piece, "NumberOfPoints") > 0) {
      vtkXMLDataElement* points = piece->FindNestedElementWithName("Points");
      vtkXMLDataElement* array =
          points != nullptr ? points->FindNestedElementWithName("DataArray") : nullptr;
      const char* comps = array != nullptr ? array->GetAttribute("NumberOfComponents") : nullptr;
      if (comps == nullptr || std::strcmp(comps, "3") != 0) {
        broken(where + ": its <Points> must hold one DataArray with NumberOfComponents=\"3\"");
      }
    }
    if (ext == "vtu") {
      checkCellSection(piece, "Cells", countAttribute(piece, "NumberOfCells"), true);
    } else {
      for (const char* section : {"Verts", "Lines", "Strips", "Polys"}) {
        checkCellSection(piece, section,
                         countAttribute(piece, (std::string("NumberOf") + section).c_str()), false);
      }
    }
  }
  if (pieces == 0) {
    broken(std::string("<") + type + "> holds no <Piece>");
  }
  // Every binary or appended DataArray's header, compressed or not, is held
  // to what the file holds before VTK reads and allocates from it.
  const char* compressor = root->GetAttribute("compressor");
  {
    HeaderReader h;
    h.bytes = bytes;
    const char* header = root->GetAttribute("header_type");
    h.wordSize = header != nullptr && std::strcmp(header, "UInt64") == 0 ? 8 : 4;
    const char* order = root->GetAttribute("byte_order");
    h.bigEndian = order != nullptr && std::strcmp(order, "BigEndian") == 0;
    vtkXMLDataElement* appendedData = root->FindNestedElementWithName("AppendedData");
    const char* encoding = appendedData ? appendedData->GetAttribute("encoding") : nullptr;
    const std::int64_t appended = appendedData ? parser->GetAppendedDataPosition() : -1;
    // Every DataArray of the file, in order: the tags and the parsed
    // elements must be as many (a tag inside a comment would shift them).
    const std::string_view xml =
        bytes.substr(0, appended >= 0 ? static_cast<std::size_t>(appended) : bytes.size());
    const std::vector<std::size_t> inlineAt = inlineStarts(xml);
    if (static_cast<int>(inlineAt.size()) != countArrays(root)) {
      broken("its <DataArray> tags and elements disagree (one inside a comment?)");
    }
    std::size_t arrayIndex = 0;
    checkCompressedHeaders(root, h, appended,
                           encoding == nullptr || std::strcmp(encoding, "raw") != 0, inlineAt,
                           arrayIndex, compressor != nullptr && compressor[0] != '\0');
  }
  if (ext == "vtu") {
    // With the compressed headers bounded, VTK's parser reads the cell types
    // and any polyhedron faces for the check.
    parser->SetCompressor(compressorNamed(compressor));
    const bool compressed = compressor != nullptr && compressor[0] != '\0';
    const std::uint64_t limit = valueLimit(bytes.size(), compressed);
    int index = 0;
    for (int i = 0; i < data->GetNumberOfNestedElements(); ++i) {
      vtkXMLDataElement* piece = data->GetNestedElement(i);
      if (!named(piece, "Piece")) {
        continue;
      }
      const long long cells = countAttribute(piece, "NumberOfCells");
      if (cells > 0) {
        checkPolyhedronFaces(parser, piece->FindNestedElementWithName("Cells"),
                             countAttribute(piece, "NumberOfPoints"), cells, limit,
                             "Piece " + std::to_string(index));
      }
      ++index;
    }
  }
}

} // namespace qv
