// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The tokens and values of a legacy .vtk file as VtkLegacyReader reads them:
// keywords as text, values as text or big-endian binary, every count checked
// against the bytes left before anything is reserved. The data types by
// their classic names and the fixed-width vtktype* names of 5.1 files.
#include "meshio/formats/MeshFormatError.h"
#include "meshio/formats/TextScan.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace qv::vtklegacy {

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

inline std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) {
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return u;
}

inline std::string lower(std::string_view s) {
  std::string l(s);
  for (char& c : l) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return l;
}

// A data type by the name VTK's classic writers give it: VTK 9.1 and later
// (and meshio 7) write the fixed-width vtktype* names in 5.1 files; both
// name the same types. Lower case in, "" for a type quatview does not read
// (bit, string, variant).
inline std::string canonicalType(const std::string& t) {
  static const std::pair<const char*, const char*> fixedWidth[] = {
      {"vtktypeint8", "char"},          {"vtktypeuint8", "unsigned_char"},
      {"vtktypeint16", "short"},        {"vtktypeuint16", "unsigned_short"},
      {"vtktypeint32", "int"},          {"vtktypeuint32", "unsigned_int"},
      {"vtktypeint64", "vtktypeint64"}, {"vtktypeuint64", "vtktypeuint64"},
      {"vtktypefloat32", "float"},      {"vtktypefloat64", "double"},
      {"signed_char", "char"}};
  for (const auto& [name, classic] : fixedWidth) {
    if (t == name) {
      return classic;
    }
  }
  static const char* classic[] = {"char",  "unsigned_char", "short",    "unsigned_short",
                                  "int",   "unsigned_int",  "long",     "unsigned_long",
                                  "float", "double",        "vtkidtype"};
  for (const char* name : classic) {
    if (t == name) {
      return t;
    }
  }
  return "";
}

// Bytes of one binary value of a canonical type.
inline std::size_t typeSize(const std::string& t) {
  if (t == "unsigned_char" || t == "char") {
    return 1;
  }
  if (t == "unsigned_short" || t == "short") {
    return 2;
  }
  if (t == "unsigned_int" || t == "int" || t == "float") {
    return 4;
  }
  return 8; // long, unsigned_long, double, vtkidtype, vtktype(u)int64
}

inline bool isIntegerType(const std::string& t) {
  return t != "float" && t != "double";
}

class VtkLegacyCursor {
public:
  explicit VtkLegacyCursor(std::string_view s) : s_(s) {}
  void setBinary(bool binary) { binary_ = binary; }

  bool atEnd() {
    skipSpace();
    return pos_ >= s_.size();
  }
  std::string_view token() {
    skipSpace();
    const std::size_t start = pos_;
    while (pos_ < s_.size() && !isSpace(s_[pos_])) {
      ++pos_;
    }
    return s_.substr(start, pos_ - start);
  }
  std::string_view peek() {
    const std::size_t keep = pos_;
    const std::string_view t = token();
    pos_ = keep;
    return t;
  }
  // The rest of the current line (for names, titles, METADATA lines).
  std::string_view line() {
    const std::size_t start = pos_;
    while (pos_ < s_.size() && s_[pos_] != '\n') {
      ++pos_;
    }
    std::string_view l = s_.substr(start, pos_ - start);
    if (pos_ < s_.size()) {
      ++pos_;
    }
    if (!l.empty() && l.back() == '\r') {
      l.remove_suffix(1);
    }
    return l;
  }
  long long count(const std::string& what) {
    const std::string_view t = token();
    long long n = 0;
    if (!parseInteger(t, n) || n < 0) {
      throw MeshFormatError("legacy VTK " + what + " has an invalid count " + qv::quoted(t));
    }
    // Nothing counted can take less than a byte: this also keeps every
    // product of counts (values = tuples x components) far from overflow.
    if (static_cast<std::uint64_t>(n) > s_.size()) {
      throw MeshFormatError("legacy VTK " + what + " declares " + std::to_string(n) +
                            ", more than its " + std::to_string(s_.size()) + " bytes can hold");
    }
    return n;
  }
  // n values of `type`, each checked to fit the data left (before anything
  // is reserved: a 100-byte file cannot ask for gigabytes).
  void values(const std::string& typeName, long long n, const std::string& what,
              std::vector<double>& out) {
    const std::string type = known(typeName, what);
    const std::size_t size = typeSize(type);
    checkRoom(n, size, what);
    out.resize(static_cast<std::size_t>(n));
    if (binary_) {
      readBinary(type, size, out, what);
      return;
    }
    for (auto& v : out) {
      const std::string_view t = token();
      if (t.empty()) {
        throw MeshFormatError("legacy VTK " + what + " ends after " +
                              std::to_string(&v - out.data()) + " of its " + std::to_string(n) +
                              " values");
      }
      const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
        throw MeshFormatError("legacy VTK " + what + " has an invalid value " + qv::quoted(t));
      }
    }
  }

  // The canonical name of a type the file names (any case), "" for one
  // quatview does not read.
  static std::string canonical(std::string_view typeName) { return canonicalType(lower(typeName)); }
  // The same, or a MeshFormatError naming the section.
  static std::string known(std::string_view typeName, const std::string& what) {
    const std::string type = canonical(typeName);
    if (type.empty()) {
      throw MeshFormatError("legacy VTK " + what + " has data type " + qv::quoted(lower(typeName)) +
                            ", which quatview does not read");
    }
    return type;
  }

  // Steps over n values without reading them: `size` bytes each in a binary
  // file (0: unknown, which a binary file cannot step over), a token each in
  // an ASCII one. False when the values cannot be stepped over.
  bool skipValues(long long n, std::size_t size, const std::string& what) {
    if (binary_) {
      if (size == 0) {
        return false;
      }
      checkRoom(n, size, what);
      pos_ = dataStart() + static_cast<std::size_t>(n) * size;
      return true;
    }
    checkRoom(n, 1, what);
    for (long long i = 0; i < n; ++i) {
      if (token().empty()) {
        throw MeshFormatError("legacy VTK " + what + " ends after " + std::to_string(i) +
                              " of its " + std::to_string(n) + " values");
      }
    }
    return true;
  }

private:
  void checkRoom(long long n, std::size_t size, const std::string& what) {
    const std::uint64_t room = binary_ ? (s_.size() - std::min(s_.size(), dataStart())) / size
                                       : (s_.size() - pos_ + 1) / 2;
    if (static_cast<std::uint64_t>(n) > room) {
      throw MeshFormatError("legacy VTK " + what + " declares " + std::to_string(n) +
                            " values but the file can hold at most " + std::to_string(room));
    }
  }
  void skipSpace() {
    while (pos_ < s_.size() && isSpace(s_[pos_])) {
      ++pos_;
    }
  }
  // Binary data starts after the end of the keyword's line.
  std::size_t dataStart() {
    std::size_t p = pos_;
    while (p < s_.size() && s_[p] != '\n') {
      ++p;
    }
    return p + 1;
  }
  void readBinary(const std::string& type, std::size_t size, std::vector<double>& out,
                  const std::string& what) {
    pos_ = dataStart();
    if (pos_ + out.size() * size > s_.size()) {
      throw MeshFormatError("legacy VTK " + what + " ends inside its binary data");
    }
    for (auto& v : out) {
      std::uint64_t bits = 0;
      for (std::size_t i = 0; i < size; ++i) { // big-endian
        bits = (bits << 8) | static_cast<unsigned char>(s_[pos_ + i]);
      }
      pos_ += size;
      if (type == "float") {
        float f;
        const auto b32 = static_cast<std::uint32_t>(bits);
        std::memcpy(&f, &b32, 4);
        v = f;
      } else if (type == "double") {
        std::memcpy(&v, &bits, 8);
      } else if (type == "char" || type == "short" || type == "int" || type == "long" ||
                 type == "vtkidtype" || type == "vtktypeint64") {
        const int shift = static_cast<int>(64 - 8 * size);
        v = static_cast<double>(static_cast<std::int64_t>(bits << shift) >> shift);
      } else {
        v = static_cast<double>(bits);
      }
    }
  }

  std::string_view s_;
  bool binary_ = false;
  std::size_t pos_ = 0;
};

} // namespace qv::vtklegacy
