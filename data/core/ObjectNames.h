// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How quatview names objects, for every layer: the scene when it adds one,
// a version 1 session being read (it named objects so), the ParaView script.
#include <functional>
#include <string>

namespace qv {

// A name not yet `taken`: `base` itself ("mesh" when empty), else
// "base (2)", "base (3)", ... (as a file manager names copies).
inline std::string uniqueSceneName(const std::string& base,
                                   const std::function<bool(const std::string&)>& taken) {
  const std::string stem = base.empty() ? std::string("mesh") : base;
  std::string name = stem;
  for (int n = 2; taken(name); ++n) {
    name = stem + " (" + std::to_string(n) + ")";
  }
  return name;
}

} // namespace qv
