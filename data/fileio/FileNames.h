// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Case-blind names: extensions (".PLY" is a PLY file) and keywords in files
// ("SOLID"). ASCII only, so the C locale the Qt application sets from the
// environment cannot change what a file is.
#include <filesystem>
#include <string>
#include <string_view>

namespace qv {

inline std::string lowerAscii(std::string_view s) {
  std::string r(s);
  for (char& c : r) {
    if (c >= 'A' && c <= 'Z') {
      c = static_cast<char>(c - 'A' + 'a');
    }
  }
  return r;
}

// The extension with its dot, lower-cased: "mesh.PLY" -> ".ply".
inline std::string lowerExtension(const std::filesystem::path& path) {
  return lowerAscii(path.extension().string());
}

// A file name from an object name, for files quatview writes beside an
// export: letters, digits, '-', '_' and '.' kept, anything else '_'
// ("mesh" for an empty name).
inline std::string safeFileStem(std::string_view name) {
  std::string s;
  for (const char c : name) {
    const bool kept = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '-' || c == '_' || c == '.';
    s += kept ? c : '_';
  }
  return s.empty() ? std::string("mesh") : s;
}

} // namespace qv
