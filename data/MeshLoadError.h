#pragma once
#include <stdexcept>
#include <string>

namespace qv {

// A mesh file that cannot be loaded. what() is one line: "FILE: problem".
class MeshLoadError : public std::runtime_error {
public:
  MeshLoadError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

private:
  std::string file_;
  std::string problem_;
};

} // namespace qv
