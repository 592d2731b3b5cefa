// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Where a run's time goes before its picture (issue 16): with the
// environment variable QUATVIEW_STARTUP_PROFILE=1, each mark prints
//   quatview: startup: PHASE at N ms (+D ms)
// to standard error, N from the process's start as the kernel counts it
// (its start time, in clock ticks: 10 ms steps) and D since the last mark.
// The first mark, "main", is what shared-library loading, relocation and
// static initialisation cost before main(). Without the variable, marks
// cost one branch.
namespace qv {

void startupMark(const char* phase);

} // namespace qv
