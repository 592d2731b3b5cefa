// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The whole program behind main(): parse, then run the window.
namespace qv {
int runQuatview(int argc, char** argv);
}
