// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Little-endian integers in file bytes (binary STL, PLY, OM and the canonical
// copies), read and written byte by byte, so no host byte order or alignment
// matters.
#include <cstddef>
#include <cstdint>
#include <string>

namespace qv {

// The n-byte (n <= 8) unsigned little-endian integer at p.
inline std::uint64_t loadLE(const char* p, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < n; ++i) {
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(p[i])) << (8 * i);
  }
  return v;
}

inline std::uint32_t loadLE32(const char* p) {
  return static_cast<std::uint32_t>(loadLE(p, 4));
}

inline void appendLE32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    out += static_cast<char>((v >> (8 * i)) & 0xffu);
  }
}

} // namespace qv
