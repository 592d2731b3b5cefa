// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A file that could not be read or written. what() is one line,
// "FILE: problem"; file() and problem() give the two parts. The loaders and
// writers throw their own subclasses (MeshLoadError, MeshSaveError), so a
// caller can tell a failed load from a failed save.
#include <stdexcept>
#include <string>

namespace qv {

// Text from a file, fit for a message: one line of printable ASCII, each
// byte outside it as '?' (a name in a listing may hold anything).
inline std::string printableText(std::string text) {
  for (char& c : text) {
    const auto u = static_cast<unsigned char>(c);
    c = u < 0x20 || u >= 0x7f ? '?' : c;
  }
  return text;
}

class FileError : public std::runtime_error {
public:
  FileError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

private:
  std::string file_;
  std::string problem_;
};

} // namespace qv
