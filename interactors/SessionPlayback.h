// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Between a camera session and a view: apply a sample (camera and object
// matrices) or capture the current state as a key frame.
#include "scene/Scene.h"
#include "session/Session.h"
#include "session/SessionInterpolation.h"

#include <string>
#include <vector>

namespace qv {

class ViewController;

// Sets the trackball state, the matrices of the objects the sample names
// (by id, so a renamed object still plays; ids no object has are ignored),
// the section plane when the sample has one and the data time when it has
// one (scene/SceneTime.h: with `waitForSteps` every series shows its step
// before the frame, as an export must; a window's playback does not wait),
// and refreshes the actors (measurements follow their objects). Returns the
// messages of steps that could not be shown.
std::vector<std::string> applySessionSample(const SessionSample& sample, ViewController& view,
                                            Scene& scene, bool waitForSteps = true);

// A key frame at `time` holding the camera, every object's world matrix,
// the section plane once one was shown (a plane never shown is not keyed)
// and the data time when a series is open.
Keyframe captureKeyframe(double time, const ViewController& view, const Scene& scene);

} // namespace qv
