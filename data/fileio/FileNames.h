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

} // namespace qv
