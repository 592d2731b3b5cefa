// SPDX-License-Identifier: BSD-3-Clause
// A session's mesh paths, relative in the file and absolute in memory
// (SessionJson.h): the paths of a series' step files too.
#include "session/SessionJson.h"

#include <filesystem>

namespace qv {
namespace fs = std::filesystem;

std::vector<MeshEntry> resolveMeshPaths(const Session& s, const std::string& sessionFilePath) {
  const fs::path folder = fs::absolute(fs::path(sessionFilePath)).parent_path();
  std::vector<MeshEntry> out;
  for (const MeshEntry& m : s.meshes) {
    const fs::path p(m.path);
    out.push_back(m);
    const auto absolute = [&](const std::string& written) {
      const fs::path w(written);
      return (w.is_absolute() ? w : folder / w).lexically_normal().string();
    };
    if (!m.path.empty()) {
      out.back().path = absolute(m.path);
    }
    for (std::string& step : out.back().steps) {
      step = absolute(step);
    }
  }
  return out;
}

Session withRelativeMeshPaths(const Session& s, const std::string& sessionFilePath) {
  const fs::path folder = fs::absolute(fs::path(sessionFilePath)).parent_path().lexically_normal();
  Session out = s;
  const auto relative = [&](std::string& path) {
    const fs::path p(path);
    if (p.is_absolute()) {
      const fs::path rel = p.lexically_normal().lexically_relative(folder);
      if (!rel.empty()) {
        path = rel.generic_string();
      }
    }
  };
  for (MeshEntry& m : out.meshes) {
    relative(m.path);
    for (std::string& step : m.steps) {
      relative(step);
    }
  }
  return out;
}

} // namespace qv
