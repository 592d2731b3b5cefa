// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A uniquely named file created exclusively (mkstemps) and removed again when
// it goes out of scope, unless released. The suffix is kept because OpenMesh
// picks its reader and writer by extension.
#include <filesystem>
#include <string>
#include <string_view>

namespace qv {

class ScratchFile {
public:
  // Creates "<dir>/<prefix>XXXXXX<suffix>"; throws std::system_error.
  ScratchFile(const std::filesystem::path& dir, const std::string& prefix,
              const std::string& suffix);
  ~ScratchFile();
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  const std::string& path() const { return path_; }
  // Replaces the content; throws std::system_error.
  void write(std::string_view bytes);
  // Flushes the content to the disk; throws std::system_error.
  void sync();
  // The file now belongs to someone else (it was renamed): do not remove it.
  void release() { released_ = true; }

private:
  std::string path_;
  bool released_ = false;
};

} // namespace qv
