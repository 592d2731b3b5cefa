// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Held around every OpenMesh read or write. It serialises them: OpenMesh's
// readers and writers are singletons that keep per-file state in members
// (header options, counts, the OBJ directory), and its log streams are
// global, while quatview loads on worker threads and saves on the GUI thread.
// And it silences those log streams meanwhile: the readers print warnings
// about files already judged here, and quatview reports problems itself, once,
// in one line. Validation, which is most of the work, runs outside the lock.
#include <OpenMesh/Core/System/omstream.hh>

#include <mutex>

namespace qv {

class OpenMeshQuiet {
public:
  OpenMeshQuiet()
      : lock_(mutex()), err_(omerr().is_enabled()), log_(omlog().is_enabled()),
        out_(omout().is_enabled()) {
    omerr().disable();
    omlog().disable();
    omout().disable();
  }
  ~OpenMeshQuiet() {
    restore(omerr(), err_);
    restore(omlog(), log_);
    restore(omout(), out_);
  }
  OpenMeshQuiet(const OpenMeshQuiet&) = delete;
  OpenMeshQuiet& operator=(const OpenMeshQuiet&) = delete;

private:
  // Recursive, so a caller holding it may call code that takes it again.
  static std::recursive_mutex& mutex() {
    static std::recursive_mutex m;
    return m;
  }
  static void restore(OpenMesh::mostream& s, bool enabled) {
    if (enabled) {
      s.enable();
    }
  }
  std::lock_guard<std::recursive_mutex> lock_;
  bool err_, log_, out_;
};

} // namespace qv
