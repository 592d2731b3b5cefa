// SPDX-License-Identifier: BSD-3-Clause
#include "meshio/formats/PlyHeader.h"

#include "meshio/formats/MeshFileScan.h"
#include "meshio/formats/TextScan.h"

#include <algorithm>
#include <charconv>

namespace qv {
namespace {

bool parseType(std::string_view s, PlyType& t) {
  struct Name {
    std::string_view name;
    PlyType type;
  };
  static constexpr Name kNames[] = {
      {"char", PlyType::Int8},       {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},     {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16},   {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},     {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32},   {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64},
  };
  for (const Name& n : kNames) {
    if (n.name == s) {
      t = n.type;
      return true;
    }
  }
  return false;
}

std::string_view trimmed(std::string_view s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) {
    return {};
  }
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

} // namespace

std::size_t plyTypeSize(PlyType type) {
  switch (type) {
  case PlyType::Int8:
  case PlyType::UInt8:
    return 1;
  case PlyType::Int16:
  case PlyType::UInt16:
    return 2;
  case PlyType::Int32:
  case PlyType::UInt32:
  case PlyType::Float32:
    return 4;
  case PlyType::Float64:
    return 8;
  }
  return 1;
}

bool plyTypeIsInteger(PlyType type) {
  return type != PlyType::Float32 && type != PlyType::Float64;
}

const char* plyTypeName(PlyType type) {
  switch (type) {
  case PlyType::Int8:
    return "char";
  case PlyType::UInt8:
    return "uchar";
  case PlyType::Int16:
    return "short";
  case PlyType::UInt16:
    return "ushort";
  case PlyType::Int32:
    return "int";
  case PlyType::UInt32:
    return "uint";
  case PlyType::Float32:
    return "float";
  case PlyType::Float64:
    return "double";
  }
  return "?";
}

const PlyProperty* PlyElement::find(std::string_view n) const {
  const int i = indexOf(n);
  return i < 0 ? nullptr : &properties[static_cast<std::size_t>(i)];
}

int PlyElement::indexOf(std::string_view n) const {
  for (std::size_t i = 0; i < properties.size(); ++i) {
    if (properties[i].name == n) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

const PlyElement* PlyHeader::find(std::string_view n) const {
  for (const PlyElement& e : elements) {
    if (e.name == n) {
      return &e;
    }
  }
  return nullptr;
}

namespace {

// The magic line first: a file that is not PLY at all should be told so,
// not that its header never ends.
void checkMagic(std::string_view window) {
  TextLines scan(window);
  std::string_view first;
  scan.next(first);
  const std::string_view t = trimmed(first);
  if (t != "ply" && t != "PLY") {
    throw MeshFormatError("does not start with 'ply' (first line: " + qv::quoted(t) + ")");
  }
}

// end_header within the window, before any keyword is read: without it the
// data would be read as keywords.
void checkEndHeader(std::string_view window, std::string_view bytes) {
  TextLines scan(window);
  std::string_view l;
  while (scan.next(l)) {
    const bool complete = scan.offset() <= window.size() || window.size() == bytes.size();
    if (complete && trimmed(l) == "end_header") {
      return;
    }
  }
  throw MeshFormatError("PLY header has no end_header within the first " +
                        std::to_string(PlyHeader::kMaxHeaderBytes) + " bytes");
}

PlyEncoding parseFormat(const std::vector<std::string_view>& tokens, const std::string& at) {
  if (tokens.size() < 2) {
    throw MeshFormatError(at + ": format line names no encoding");
  }
  if (tokens[1] == "ascii") {
    return PlyEncoding::Ascii;
  }
  if (tokens[1] == "binary_little_endian") {
    return PlyEncoding::BinaryLittleEndian;
  }
  if (tokens[1] == "binary_big_endian") {
    return PlyEncoding::BinaryBigEndian;
  }
  throw MeshFormatError("unknown PLY format " + qv::quoted(tokens[1]) +
                        " (expected ascii, binary_little_endian or binary_big_endian)");
}

PlyElement parseElement(const std::vector<std::string_view>& tokens, std::string_view line,
                        const PlyHeader& header, const std::string& at) {
  if (tokens.size() < 3) {
    throw MeshFormatError(at + ": element line " + qv::quoted(line) + " needs a name and a count");
  }
  PlyElement e;
  e.name = std::string(tokens[1]);
  const char* end = tokens[2].data() + tokens[2].size();
  auto r = std::from_chars(tokens[2].data(), end, e.count);
  if (r.ec != std::errc() || r.ptr != end) {
    throw MeshFormatError(at + ": element " + qv::quoted(e.name) + " has an invalid count " +
                          qv::quoted(tokens[2]));
  }
  if (header.find(e.name) != nullptr) {
    throw MeshFormatError(at + ": element " + qv::quoted(e.name) + " is declared twice");
  }
  return e;
}

PlyProperty parseProperty(const std::vector<std::string_view>& tokens, std::string_view line,
                          const PlyElement& element, const std::string& at) {
  PlyProperty p;
  std::size_t nameAt = 2;
  if (tokens.size() >= 2 && tokens[1] == "list") {
    if (tokens.size() < 5) {
      throw MeshFormatError(at + ": list property " + qv::quoted(line) +
                            " needs a count type, an item type and a name");
    }
    p.isList = true;
    if (!parseType(tokens[2], p.countType) || !plyTypeIsInteger(p.countType)) {
      throw MeshFormatError(at + ": list count type " + qv::quoted(tokens[2]) +
                            " is not an integer type");
    }
    if (!parseType(tokens[3], p.type)) {
      throw MeshFormatError(at + ": unknown type " + qv::quoted(tokens[3]));
    }
    nameAt = 4;
  } else if (tokens.size() < 3) {
    throw MeshFormatError(at + ": property " + qv::quoted(line) + " needs a type and a name");
  } else if (!parseType(tokens[1], p.type)) {
    throw MeshFormatError(at + ": property " + qv::quoted(tokens[2]) + " has unknown type " +
                          qv::quoted(tokens[1]));
  }
  p.name = std::string(tokens[nameAt]);
  if (element.find(p.name) != nullptr) {
    throw MeshFormatError(at + ": property " + qv::quoted(p.name) + " of element " +
                          qv::quoted(element.name) + " is declared twice");
  }
  return p;
}

} // namespace

PlyHeader parsePlyHeader(std::string_view bytes) {
  // Everything is looked for in a bounded window only.
  const std::string_view window = bytes.substr(0, PlyHeader::kMaxHeaderBytes);
  checkMagic(window);
  checkEndHeader(window, bytes);
  PlyHeader header;
  TextLines lines(window);
  std::string_view line;
  std::vector<std::string_view> tokens;
  bool haveFormat = false;
  while (lines.next(line)) {
    const std::size_t n = lines.lineNumber();
    const std::string at = "PLY header line " + std::to_string(n);
    if (line.find('\0') != std::string_view::npos) {
      throw MeshFormatError(at + " contains a NUL byte (is the header binary?)");
    }
    const std::string_view t = trimmed(line);
    if (n == 1) {
      continue; // the magic line, checked above
    }
    if (t == "end_header") {
      header.dataOffset = std::min(lines.offset(), bytes.size());
      break;
    }
    splitTokens(t, tokens, 0);
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info") {
      continue;
    }
    const std::string_view k = tokens[0];
    if (k == "format") {
      header.encoding = parseFormat(tokens, at);
      haveFormat = true;
    } else if (k == "element") {
      header.elements.push_back(parseElement(tokens, t, header, at));
    } else if (k == "property") {
      if (header.elements.empty()) {
        throw MeshFormatError(at + ": property before any element");
      }
      PlyElement& e = header.elements.back();
      e.properties.push_back(parseProperty(tokens, t, e, at));
    } else {
      throw MeshFormatError(at + " has an unknown keyword " + qv::quoted(k));
    }
  }
  if (!haveFormat) {
    throw MeshFormatError("PLY header has no format line");
  }
  for (const PlyElement& e : header.elements) {
    if (e.properties.empty() && e.count > 0) {
      throw MeshFormatError("PLY element " + qv::quoted(e.name) + " has " +
                            std::to_string(e.count) + " records but no properties");
    }
  }
  return header;
}

} // namespace qv
