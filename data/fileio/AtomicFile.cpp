// SPDX-License-Identifier: BSD-3-Clause
#include "fileio/AtomicFile.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <system_error>

namespace qv {
namespace fs = std::filesystem;

std::string temporarySibling(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::random_device rd;
  const std::string tag = std::to_string(rd() % 100000000u);
  return (dir / ("." + target.stem().string() + ".tmp" + tag + target.extension().string()))
      .string();
}

void writeFileAtomically(const std::string& path, const std::string& bytes) {
  const std::string tmp = temporarySibling(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error(path + ": cannot write here (folder missing or not writable)");
    }
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw std::runtime_error(path + ": write failed (disk full?); any old file is unchanged");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot replace the file: " + ec.message());
  }
}

} // namespace qv
