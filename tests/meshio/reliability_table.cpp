// SPDX-License-Identifier: BSD-3-Clause
// Prints the Markdown table of docs/reliability.md: every hostile case and
// the exact message quatview's loader gives for it (file names shortened to
// the case's name, since the scratch directory differs per run).
#include "HostileCases.h"
#include "meshio/MeshLoadError.h"
#include "meshio/MeshLoader.h"

#include <iostream>

namespace {
std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|') {
      out += "\\|";
    } else {
      out += c;
    }
  }
  return out;
}
} // namespace

int main() {
  qvtest::TempDir dir;
  std::cout << "| file | what it is | quatview's message |\n|---|---|---|\n";
  int failures = 0;
  for (const qvtest::HostileCase& c : qvtest::hostileCases()) {
    std::string message;
    try {
      qvtest::openAsTheAppDoes(qvtest::materialize(c, dir));
      message = "(loaded without an error!)";
      ++failures;
    } catch (const qv::MeshLoadError& e) {
      message = c.file + ": " + e.problem();
    }
    std::cout << "| " << c.file << " | " << cell(c.what) << " | `" << cell(message) << "` |\n";
  }
  std::cout << "\n| file | what it is | what quatview loads |\n|---|---|---|\n";
  for (const qvtest::AcceptedCase& c : qvtest::acceptedCases()) {
    std::string result;
    try {
      result = qvtest::describeLoad(qv::loadMesh(dir.write(c.file, c.bytes)));
    } catch (const qv::MeshLoadError& e) {
      result = std::string("(failed: ") + e.what() + ")";
      ++failures;
    }
    std::cout << "| " << c.file << " | " << cell(c.what) << " | " << cell(result) << " |\n";
  }
  return failures == 0 ? 0 : 1;
}
