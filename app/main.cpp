// SPDX-License-Identifier: BSD-3-Clause
#include "Application.h"
#include "MallocArenas.h"

int main(int argc, char** argv) {
  qv::useOneMallocArena(); // before any thread exists
  return qv::runQuatview(argc, argv);
}
