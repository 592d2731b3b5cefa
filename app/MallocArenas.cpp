// SPDX-License-Identifier: BSD-3-Clause
#include "MallocArenas.h"

#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace qv {

void useOneMallocArena() {
#if defined(__GLIBC__) && defined(M_ARENA_MAX)
  const char* env = std::getenv("QUATVIEW_MALLOC_ARENAS");
  if (env != nullptr && std::strcmp(env, "0") == 0) {
    return;
  }
  (void)mallopt(M_ARENA_MAX, 1); // advice: a malloc without arenas ignores it
#endif
}

} // namespace qv
