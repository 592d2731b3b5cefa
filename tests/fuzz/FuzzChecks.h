// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Checks shared by the fuzz entry points (FuzzEntryPoints.cpp and
// FuzzSessionEntry.cpp): the promises every parser's result must keep.
#include "FuzzEntryPoints.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace qvfuzz {

inline void require(bool ok, const std::string& what) {
  if (!ok) {
    throw FuzzInvariantError(what);
  }
}

// One printable ASCII line: what every quatview message promises.
inline bool printableLine(const std::string& s) {
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) {
      return false;
    }
  }
  return true;
}

// The text with every byte outside printable ASCII as \xNN, for messages.
inline std::string visible(const std::string& s) {
  static const char* const kHex = "0123456789abcdef";
  std::string out;
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f || c == '\\') {
      out += std::string("\\x") + kHex[u >> 4] + kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

inline bool oneLine(const std::string& s) {
  return s.find_first_of("\r\n") == std::string::npos;
}

inline bool startsWith(const std::string& s, const std::string& prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

inline std::string asText(const std::uint8_t* data, std::size_t size) {
  return size == 0 ? std::string() : std::string(reinterpret_cast<const char*>(data), size);
}

} // namespace qvfuzz
