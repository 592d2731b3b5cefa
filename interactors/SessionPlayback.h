// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Between a camera session and a view: apply a sample (camera and object
// matrices) or capture the current state as a key frame.
#include "scene/Scene.h"
#include "session/Session.h"
#include "session/SessionInterpolation.h"

namespace qv {

class ViewController;

// Sets the trackball state, the matrices of the objects the sample names
// (by id, so a renamed object still plays; ids no object has are ignored) and the section plane
// when the sample has one, and refreshes the actors (measurements follow their objects).
void applySessionSample(const SessionSample& sample, ViewController& view, Scene& scene);

// A key frame at `time` holding the camera, every object's world matrix and
// the section plane once one was shown (a plane never shown is not keyed).
Keyframe captureKeyframe(double time, const ViewController& view, const Scene& scene);

} // namespace qv
