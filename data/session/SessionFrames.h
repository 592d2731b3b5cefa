// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Which frames an export of a session renders: frame i shows playback time
// i / fps, for i = 0 .. floor(length * fps), where length is one cycle (the
// session once; for repeat one period; for ping-pong there and back).
// quatview's exporter and the ParaView script generator both use these.
#include "session/Session.h"

namespace qv {

double exportLength(const Session& s);
int exportFrameCount(const Session& s, double fps);
double exportFrameTime(int frame, double fps);

} // namespace qv
