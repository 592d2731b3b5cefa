// SPDX-License-Identifier: BSD-3-Clause
#include "fileio/ContainedPath.h"

#include <filesystem>

namespace qv {
namespace fs = std::filesystem;

namespace {

[[noreturn]] void refuse(const std::string& written, const std::string& why) {
  throw ContainedPathError("names '" + written + "', which " + why);
}

bool printable(const std::string& s) {
  for (const char c : s) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      return false;
    }
  }
  return true;
}

} // namespace

std::string resolveContainedPath(const std::string& namingFile, const std::string& written) {
  if (written.empty()) {
    throw ContainedPathError("names a file with an empty path");
  }
  if (!printable(written)) {
    throw ContainedPathError("names a file whose path holds control characters");
  }
  const fs::path folder = fs::absolute(fs::path(namingFile)).parent_path().lexically_normal();
  const fs::path given(written);
  const fs::path full = (given.is_absolute() ? given : folder / given).lexically_normal();
  const fs::path inside = full.lexically_relative(folder);
  if (inside.empty() || *inside.begin() == ".." || inside == ".") {
    refuse(written, "is outside its folder (the files it names must be in its folder or below)");
  }
  std::error_code ec;
  const fs::file_status status = fs::status(full, ec);
  if (!fs::exists(status)) {
    refuse(written, "does not exist");
  }
  if (fs::is_character_file(status) || fs::is_block_file(status)) {
    refuse(written, "is a device");
  }
  if (fs::is_directory(status)) {
    refuse(written, "is a folder");
  }
  if (!fs::is_regular_file(status)) {
    refuse(written, "is not a regular file");
  }
  return full.string();
}

} // namespace qv
