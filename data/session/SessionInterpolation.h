// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Replaying a session (reference section 9.2): the camera and the object
// matrices at a time, and the cycles that map playback time onto the session.
// Pure functions; the curves are described in docs/sessions.md.
#include "session/Session.h"

#include <map>
#include <optional>
#include <string>

namespace qv {

struct SessionSample {
  CameraState camera;
  std::map<ObjectId, Mat4> objects;
  // The section plane, when the session keys one (any key frame has a clip):
  // interpolatePlane() between key frames that both have one; a key frame
  // without one is a disabled plane there. Unset when no key frame has one,
  // so replaying such a session leaves the plane a user set alone.
  std::optional<SectionPlane> clip;
  // The data time the series show (issue 31): linear between key frames
  // that have one, with the segment's easing; a key frame without one holds
  // the one before it. Unset when no key frame has one (the series stay
  // where the user put them).
  std::optional<double> dataTime;
};

// Session time covered: last - first key time, plus the closing segment when
// closed. 0 for an empty session.
double sessionDuration(const Session& s);

// Playback time (seconds since playback started) to session time: once
// clamps, repeat wraps with the period sessionDuration(), pingpong goes back
// and forth. The result starts at the first key frame's time (0 if empty).
double localTime(const Session& s, double playbackTime);

// The state at session time `time`. At a key frame's time it is that key
// frame exactly (of equal times, the last one: a zero-length segment is a
// jump). Before the first / after the last key frame of an open session it
// holds the end; a closed session is periodic. Throws std::invalid_argument
// for an empty session, key frames out of time order, or a time not finite.
SessionSample sample(const Session& s, double time);
CameraState sampleCamera(const Session& s, double time);
std::map<ObjectId, Mat4> sampleObjects(const Session& s, double time);

// Whether any key frame has a section plane (then the session sets it).
bool keysSectionPlane(const Session& s);

// The eased local parameter of a segment, u in [0, 1] -> [0, 1]; In and Out
// keep the velocity at the other end (see the .cpp).
double easeParameter(Ease ease, double u);

} // namespace qv
