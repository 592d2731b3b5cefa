// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Time in the scene (issue 31): objects that are time series
// (series/SeriesTrack.h) show the step in effect at the scene's data time.
// Setting the time never waits unless asked to: a step not loaded yet is
// asked of the object's cache, and shown when it arrives (showArrivedSteps),
// the object keeping its step meanwhile. Colouring and the threshold follow
// the step (re-resolved by name); the section plane and the measurements
// are the scene's and stay.
#include "scene/MeshBuild.h"
#include "scene/Scene.h"
#include "session/Session.h"

#include <string>
#include <vector>

namespace qv {

// Every data time some series object has, increasing, each once (empty:
// no series in the scene).
std::vector<double> sceneTimes(const Scene& scene);
bool sceneHasSeries(const Scene& scene);

struct StepShow {
  std::vector<ObjectId> pending;     // objects whose step is still loading
  std::vector<std::string> messages; // "FILE: problem": steps missing, colourings dropped
};

// Sets the data time (one Time change) and shows each series object's step
// at it: at once when loaded (or, with `wait`, once loaded), else asked for
// with the next steps in `direction` prefetched.
StepShow showDataTime(Scene& scene, double time, bool wait, int direction = 1);
// Pending steps that have loaded are shown; what is still pending.
StepShow showArrivedSteps(Scene& scene);

// Object `index` shows `step` of its series from `data`: its geometry,
// arrays and warnings become the step's (a bake the object had is applied
// to the step too), and its colouring and threshold are resolved again on
// the step's arrays (dropped, with a message, when the step lacks the
// array). One Geometry change.
std::vector<std::string> showStep(Scene& scene, std::size_t index, std::size_t step,
                                  std::shared_ptr<const StepData> data);

// After object `index`'s arrays were replaced (a step, a reload from
// `file`): its colouring and threshold resolved again by name, dropped with
// a message naming the file when the array is gone.
std::vector<std::string> followArrays(Scene& scene, std::size_t index, const std::string& file);

// Object `index`'s colouring with its range fixed to the array's range over
// every step of its series (series/SeriesRange.h); "" or what is wrong
// (not a coloured series, no finite value, a step that fails to load).
std::string fixColorRangeOverSteps(Scene& scene, std::size_t index);

// Sets the time alone (no step changes); for showDataTime.
void setSceneDataTime(Scene& scene, double time);

// The listing of the series an entry names (MeshEntry::series: its .pvd
// part or .series, its numbered files, or its step files). Throws
// MeshLoadError naming the file.
SeriesListing seriesListingOf(const MeshEntry& entry);

// The series an entry names (MeshEntry::series), listed and its first
// loadable step loaded through a new cache of `budget` bytes. Throws
// MeshLoadError naming the file.
OpenedMesh openSeries(const MeshEntry& entry, std::size_t budget);

// "step 3 (0..49), t = 0.25": the step shown, 0-based as ParaView counts
// them ("" when not a series).
std::string stepLabel(const SceneObject& object);

} // namespace qv
