// SPDX-License-Identifier: BSD-3-Clause
#include "session/Session.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

namespace qv {
namespace {

bool finiteVec(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// What the file format would refuse in a camera (see cameraStateFromJson).
const char* cameraProblem(const CameraState& c) {
  if (!(std::isfinite(c.qRot.x) && std::isfinite(c.qRot.y) && std::isfinite(c.qRot.z) &&
        std::isfinite(c.qRot.w) && finiteVec(c.center) && std::isfinite(c.zEye) && finiteVec(c.t) &&
        std::isfinite(c.viewAngle))) {
    return "a number that is not finite";
  }
  if (!(c.qRot.x * c.qRot.x + c.qRot.y * c.qRot.y + c.qRot.z * c.qRot.z + c.qRot.w * c.qRot.w >
        1e-12)) {
    return "a zero q_rot";
  }
  if (!(c.zEye > 0.0) || !(c.zEye + c.t.z > 0.0)) {
    return "the eye at or behind L";
  }
  if (!(c.viewAngle > 0.0 && c.viewAngle < 180.0)) {
    return "a view angle outside (0, 180) degrees";
  }
  return nullptr;
}

bool finiteMatrix(const Mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) {
        return false;
      }
    }
  }
  return true;
}

void requireFiniteTime(double time, const char* what) {
  if (!std::isfinite(time)) {
    throw std::invalid_argument(std::string(what) + ": the time must be finite");
  }
}

// One table per enum, so names and parsing cannot disagree.
constexpr std::array<std::pair<Interpolation, std::string_view>, 3> kInterpolations = {
    {{Interpolation::Constant, "constant"},
     {Interpolation::Linear, "linear"},
     {Interpolation::Smooth, "smooth"}}};
constexpr std::array<std::pair<Ease, std::string_view>, 4> kEases = {
    {{Ease::None, "none"}, {Ease::In, "in"}, {Ease::Out, "out"}, {Ease::InOut, "in_out"}}};
constexpr std::array<std::pair<CycleMode, std::string_view>, 3> kCycles = {
    {{CycleMode::Once, "once"}, {CycleMode::Repeat, "repeat"}, {CycleMode::PingPong, "pingpong"}}};

template <class E, std::size_t N>
std::string_view nameOf(const std::array<std::pair<E, std::string_view>, N>& table, E e) {
  for (const auto& [value, name] : table) {
    if (value == e) {
      return name;
    }
  }
  return "?";
}

template <class E, std::size_t N>
std::optional<E> valueOf(const std::array<std::pair<E, std::string_view>, N>& table,
                         std::string_view n) {
  for (const auto& [value, name] : table) {
    if (name == n) {
      return value;
    }
  }
  return std::nullopt;
}

} // namespace

double closingSegmentDuration(const Session& s) {
  return s.closingDuration.value_or(s.keyframeSpacing);
}

void validateSession(const Session& s) {
  if (!(s.keyframeSpacing > 0.0) || !std::isfinite(s.keyframeSpacing)) {
    throw std::invalid_argument("session: the key frame spacing must be positive");
  }
  if (s.closingDuration && !(*s.closingDuration >= 0.0 && std::isfinite(*s.closingDuration))) {
    throw std::invalid_argument("session: the closing duration must not be negative");
  }
  if (!(s.fps > 0.0) || !std::isfinite(s.fps)) {
    throw std::invalid_argument("session: fps must be positive");
  }
  for (std::size_t i = 0; i < s.keyframes.size(); ++i) {
    const Keyframe& k = s.keyframes[i];
    const std::string where = "session: keyframes[" + std::to_string(i) + "]";
    if (!std::isfinite(k.time)) {
      throw std::invalid_argument(where + ": the time must be finite");
    }
    if (k.dataTime && !std::isfinite(*k.dataTime)) {
      throw std::invalid_argument(where + ": the data time must be finite");
    }
    if (i > 0 && k.time < s.keyframes[i - 1].time) {
      throw std::invalid_argument(where + ": the time is before the previous key frame's");
    }
    if (const char* problem = cameraProblem(k.camera)) {
      throw std::invalid_argument(where + ": the camera has " + problem);
    }
    for (const auto& [id, m] : k.objects) {
      if (!finiteMatrix(m)) {
        throw std::invalid_argument(where + ": object " + std::to_string(id) +
                                    " has a number that is not finite");
      }
    }
    if (k.clip) {
      std::string problem = sectionPlaneProblem(k.clip->origin, k.clip->normal);
      if (problem.empty() && std::abs(glm::length(k.clip->normal) - 1.0) > 1e-9) {
        problem = "the normal is not unit length";
      }
      if (!problem.empty()) {
        throw std::invalid_argument(where + ": section plane: " + problem);
      }
    }
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < s.measurements.size(); ++i) {
    const Measurement& m = s.measurements[i];
    const std::string where = "session: measurements[" + std::to_string(i) + "]";
    const auto finite = [](const Vec3& v) {
      return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    if (m.name.empty() || m.a.object == kNoObject || m.b.object == kNoObject) {
      throw std::invalid_argument(where + ": the name and both objects must be given");
    }
    if (!finite(m.a.point) || !finite(m.b.point) || !(m.distance >= 0.0) ||
        !std::isfinite(m.distance)) {
      throw std::invalid_argument(where + ": a point or the distance is not finite");
    }
    if (!names.insert(m.name).second) {
      throw std::invalid_argument(where + ": the name " + m.name + " is used twice");
    }
  }
  for (const auto& [name, camera] : s.bookmarks) {
    if (const char* problem = cameraProblem(camera)) {
      throw std::invalid_argument("session: bookmark " + name + ": the camera has " + problem);
    }
  }
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    const MeshEntry& m = s.meshes[i];
    const std::string where = "session: meshes[" + std::to_string(i) + "]";
    if (m.path.empty() == m.generated.empty()) {
      throw std::invalid_argument(
          where + (m.path.empty() ? ": the path is empty" : ": both a path and a shape"));
    }
    if (!m.generated.empty() && m.generated != kGeneratedTrefoil) {
      throw std::invalid_argument(where + ": quatview makes no shape \"" + m.generated +
                                  "\" (it makes " + kGeneratedTrefoil + ")");
    }
  }
  if (s.size && !(s.size->width > 0 && s.size->height > 0)) {
    throw std::invalid_argument("session: the size hint must be positive");
  }
}

void validateSessionReferences(const Session& s) {
  std::set<ObjectId> ids;
  for (std::size_t i = 0; i < s.meshes.size(); ++i) {
    const std::string where = "session: meshes[" + std::to_string(i) + "]";
    if (s.meshes[i].id == kNoObject) {
      throw std::invalid_argument(where + ": no id");
    }
    if (!ids.insert(s.meshes[i].id).second) {
      throw std::invalid_argument(where + ": the id " + std::to_string(s.meshes[i].id) +
                                  " is used twice");
    }
  }
  for (std::size_t i = 0; i < s.keyframes.size(); ++i) {
    for (const auto& entry : s.keyframes[i].objects) {
      if (ids.count(entry.first) == 0) {
        throw std::invalid_argument("session: keyframes[" + std::to_string(i) + "]: object " +
                                    std::to_string(entry.first) + " is none of the meshes");
      }
    }
  }
  for (std::size_t i = 0; i < s.measurements.size(); ++i) {
    for (const ObjectId id : {s.measurements[i].a.object, s.measurements[i].b.object}) {
      if (ids.count(id) == 0) {
        throw std::invalid_argument("session: measurements[" + std::to_string(i) + "]: object " +
                                    std::to_string(id) + " is none of the meshes");
      }
    }
  }
}

std::size_t addKeyframe(Session& s, Keyframe keyframe) {
  requireFiniteTime(keyframe.time, "addKeyframe");
  // upper_bound: after equal times, so a key added at a jump becomes its target.
  const auto at = std::upper_bound(s.keyframes.begin(), s.keyframes.end(), keyframe.time,
                                   [](double t, const Keyframe& k) { return t < k.time; });
  const auto index = static_cast<std::size_t>(at - s.keyframes.begin());
  s.keyframes.insert(at, std::move(keyframe));
  return index;
}

std::size_t addKeyframe(Session& s, double time, const CameraState& camera) {
  Keyframe k;
  k.time = time;
  k.camera = camera;
  return addKeyframe(s, std::move(k));
}

void removeKeyframe(Session& s, std::size_t index) {
  if (index >= s.keyframes.size()) {
    throw std::out_of_range("removeKeyframe: no key frame " + std::to_string(index));
  }
  s.keyframes.erase(s.keyframes.begin() + static_cast<std::ptrdiff_t>(index));
}

std::size_t moveKeyframe(Session& s, std::size_t index, double newTime) {
  if (index >= s.keyframes.size()) {
    throw std::out_of_range("moveKeyframe: no key frame " + std::to_string(index));
  }
  requireFiniteTime(newTime, "moveKeyframe");
  Keyframe k = std::move(s.keyframes[index]);
  s.keyframes.erase(s.keyframes.begin() + static_cast<std::ptrdiff_t>(index));
  k.time = newTime;
  return addKeyframe(s, std::move(k));
}

double nextKeyframeTime(const Session& s) {
  return s.keyframes.empty() ? 0.0 : s.keyframes.back().time + s.keyframeSpacing;
}

std::string_view interpolationName(Interpolation i) {
  return nameOf(kInterpolations, i);
}
std::string_view easeName(Ease e) {
  return nameOf(kEases, e);
}
std::string_view cycleModeName(CycleMode c) {
  return nameOf(kCycles, c);
}
std::optional<Interpolation> interpolationFromName(std::string_view name) {
  return valueOf(kInterpolations, name);
}
std::optional<Ease> easeFromName(std::string_view name) {
  return valueOf(kEases, name);
}
std::optional<CycleMode> cycleModeFromName(std::string_view name) {
  return valueOf(kCycles, name);
}

} // namespace qv
