#pragma once
#include <stdexcept>
#include <string>

namespace qv {

// A mesh that could not be saved. what() is one line: "FILE: problem". When it
// is thrown, any previous file at that path is unchanged.
class MeshSaveError : public std::runtime_error {
public:
  MeshSaveError(const std::string& file, const std::string& problem)
      : std::runtime_error(file + ": " + problem), file_(file), problem_(problem) {}
  const std::string& file() const { return file_; }
  const std::string& problem() const { return problem_; }

private:
  std::string file_;
  std::string problem_;
};

} // namespace qv
