// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A camera session (reference section 9.2): key frames of the trackball camera
// and of object transforms, replayed by interpolation. Plain values; the
// curves are in SessionInterpolation.h, the file format in SessionJson.h.
#include "core/ObjectId.h"
#include "fields/Coloring.h"
#include "fields/Threshold.h"
#include "inspect/Measurement.h"
#include "inspect/SectionPlane.h"
#include "math/CameraState.h"
#include "math/MathTypes.h"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace qv {

// How the segment that starts at a key frame moves towards the next one.
enum class Interpolation {
  Constant, // hold this key frame, jump at the next one
  Linear,   // slerp / lerp, constant speed within the segment
  Smooth,   // C1 curve through the key frames (squad and cubic Hermite)
};

// Reparameterises the segment's local parameter. In: starts at rest, Out:
// comes to rest, InOut: both. The velocity at the other end is kept.
enum class Ease { None, In, Out, InOut };

// How playback time maps onto the session (see localTime()).
enum class CycleMode { Once, Repeat, PingPong };

struct Keyframe {
  double time = 0.0; // seconds
  CameraState camera;
  Interpolation interpolation = Interpolation::Smooth; // of the segment starting here
  Ease ease = Ease::None;                              // of the segment starting here
  std::map<ObjectId, Mat4> objects;                    // object -> world matrix
  // The section plane; unset: not keyed (see SessionInterpolation.h).
  std::optional<SectionPlane> clip;
  // The data time the series show here (issue 31); unset: not keyed (see
  // SessionInterpolation.h).
  std::optional<double> dataTime;

  bool operator==(const Keyframe& o) const {
    return time == o.time && camera == o.camera && interpolation == o.interpolation &&
           ease == o.ease && objects == o.objects && clip == o.clip && dataTime == o.dataTime;
  }
  bool operator!=(const Keyframe& o) const { return !(*this == o); }
};

// How a mesh entry is a time series (issue 31): not one; the .pvd or
// .series its path is (MeshEntry::part picks a .pvd's part); the numbered
// files its path is one of (listed again when opened, so new steps come);
// the files of MeshEntry::steps.
enum class SeriesSource { None, Listing, Numbered, Files };

// An object the session shows: a mesh file, or a shape quatview makes (the
// sample a start with no file shows). In a file the path is relative to the
// session file; resolveMeshPaths() (SessionJson.h) makes it absolute. Key
// frames and measurements name it by `id`, so a rename keeps them.
struct MeshEntry {
  MeshEntry() = default;
  MeshEntry(std::string n, std::string p, bool c = true, Coloring col = {})
      : name(std::move(n)), path(std::move(p)), clipped(c), coloring(std::move(col)) {}
  ObjectId id = kNoObject;
  std::string name;
  std::string path;      // empty for a made shape
  std::string generated; // the shape made when there is no path (kGeneratedShapes)
  bool clipped = true;   // the section plane cuts it (false: kept whole)
  Coloring coloring;     // by a field, when active
  Threshold threshold;   // show only the cells in a range, when active
  SeriesSource series = SeriesSource::None;
  std::string part;               // a .pvd's part ("" all of it)
  std::vector<std::string> steps; // SeriesSource::Files: the step files, in time order

  bool operator==(const MeshEntry& o) const {
    return id == o.id && name == o.name && path == o.path && generated == o.generated &&
           clipped == o.clipped && coloring == o.coloring && threshold == o.threshold &&
           series == o.series && part == o.part && steps == o.steps;
  }
  bool operator!=(const MeshEntry& o) const { return !(*this == o); }
};

// The shapes a session may ask quatview to make (MeshEntry::generated).
inline constexpr const char* kGeneratedTrefoil = "trefoil";

struct SizeHint {
  int width = 0;
  int height = 0;

  bool operator==(const SizeHint& o) const { return width == o.width && height == o.height; }
  bool operator!=(const SizeHint& o) const { return !(*this == o); }
};

// Invariant: key frames in non-decreasing time order (the editing helpers keep
// it; sample() and the file writer refuse anything else). Equal times are
// allowed and make a jump.
struct Session {
  std::vector<Keyframe> keyframes;
  CycleMode cycle = CycleMode::Once;
  bool closed = false; // the last key frame flows back into the first
  // Duration of the closing segment; unset means keyframeSpacing.
  std::optional<double> closingDuration;
  double keyframeSpacing = 1.0; // seconds between appended key frames
  std::vector<MeshEntry> meshes;
  std::map<std::string, CameraState> bookmarks; // named views
  double fps = 30.0;                            // playback hint
  std::optional<SizeHint> size;                 // view size hint, pixels
  std::vector<Measurement> measurements;        // not keyed: they hold for the whole session

  bool operator==(const Session& o) const {
    return keyframes == o.keyframes && cycle == o.cycle && closed == o.closed &&
           closingDuration == o.closingDuration && keyframeSpacing == o.keyframeSpacing &&
           meshes == o.meshes && bookmarks == o.bookmarks && fps == o.fps && size == o.size &&
           measurements == o.measurements;
  }
  bool operator!=(const Session& o) const { return !(*this == o); }
};

// The closing segment's duration: closingDuration, or the spacing.
double closingSegmentDuration(const Session& s);

// Throws std::invalid_argument naming the first problem: anything the file
// format would refuse (times not finite or out of order, spacing or fps not
// positive, closing duration negative, a camera cameraStateFromJson refuses,
// a matrix not finite, a mesh with neither a path nor a shape, a shape
// quatview does not make, a size hint not positive). An empty session is
// valid.
void validateSession(const Session& s);

// What a session file must also hold together (the writer and the reader
// check it; a session being edited in memory need not): every mesh has an id
// of its own, not 0, and every object a key frame or a measurement names is
// one of the meshes. Throws std::invalid_argument naming the first problem.
void validateSessionReferences(const Session& s);

// Inserts a key frame after any with the same time, so the order holds;
// returns its index. The new key frame is smooth, not eased, no objects.
std::size_t addKeyframe(Session& s, double time, const CameraState& camera);
std::size_t addKeyframe(Session& s, Keyframe keyframe);
// Throws std::out_of_range for a bad index.
void removeKeyframe(Session& s, std::size_t index);
// Gives key frame `index` a new time and re-sorts; returns its new index.
std::size_t moveKeyframe(Session& s, std::size_t index, double newTime);
// Where the next appended key frame goes: last time + spacing (0 if empty).
double nextKeyframeTime(const Session& s);

// The spellings used by the file format and the user interface.
std::string_view interpolationName(Interpolation i);
std::string_view easeName(Ease e);
std::string_view cycleModeName(CycleMode c);
std::optional<Interpolation> interpolationFromName(std::string_view name);
std::optional<Ease> easeFromName(std::string_view name);
std::optional<CycleMode> cycleModeFromName(std::string_view name);

} // namespace qv
