// SPDX-License-Identifier: BSD-3-Clause
#include "session/SessionInterpolation.h"

#include "math/QuatInterp.h"
#include "math/Quaternion.h"
#include "math/Transforms.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace qv {
namespace {

// A segment of the curve: key `from` flows into key `to` (to = 0 for the
// closing segment of a closed session).
struct Span {
  std::size_t from = 0;
  std::size_t to = 0;
  double start = 0.0;
  double duration = 0.0;
};

std::optional<Span> spanFrom(const Session& s, std::size_t k) {
  const auto& ks = s.keyframes;
  if (k + 1 < ks.size()) {
    return Span{k, k + 1, ks[k].time, ks[k + 1].time - ks[k].time};
  }
  if (s.closed) {
    return Span{k, 0, ks[k].time, closingSegmentDuration(s)};
  }
  return std::nullopt;
}

std::optional<Span> spanTo(const Session& s, std::size_t k) {
  if (k > 0) {
    return spanFrom(s, k - 1);
  }
  return s.closed ? spanFrom(s, s.keyframes.size() - 1) : std::nullopt;
}

// A neighbouring segment shapes a key's tangent only if the curve really flows
// through it: a jump (zero length) or a hold (constant) makes the key an end.
bool flows(const Session& s, const std::optional<Span>& span) {
  return span && span->duration > 0.0 &&
         s.keyframes[span->from].interpolation != Interpolation::Constant;
}

// What a curve interpolates: a rotation and N numbers that move linearly.
template <std::size_t N> struct Track {
  Quat q;
  std::array<double, N> v{};
};
template <std::size_t N> using Numbers = std::array<double, N>;

// Camera numbers: L (3), t_x, t_y, log(z_eye + t_z), log(z_eye), view angle.
// The eye distance and z_eye move geometrically (a zoom by a constant factor
// per second), so they can never reach zero.
using CameraTrack = Track<8>;
constexpr double kTinyDistance = 1e-300;
constexpr double kMinViewAngle = 1e-6;
constexpr double kMaxViewAngle = 180.0 - 1e-6;

CameraTrack cameraTrack(const CameraState& c) {
  return {renormalize(c.qRot),
          {c.center.x, c.center.y, c.center.z, c.t.x, c.t.y,
           std::log(std::max(c.zEye + c.t.z, kTinyDistance)),
           std::log(std::max(c.zEye, kTinyDistance)), c.viewAngle}};
}

CameraState cameraFromTrack(const CameraTrack& k, bool parallel) {
  CameraState c;
  c.qRot = renormalize(k.q);
  c.center = Vec3(k.v[0], k.v[1], k.v[2]);
  c.zEye = std::exp(k.v[6]);
  c.t = Vec3(k.v[3], k.v[4], std::exp(k.v[5]) - c.zEye);
  // A cubic may overshoot; the angle stays a valid one.
  c.viewAngle = std::clamp(k.v[7], kMinViewAngle, kMaxViewAngle);
  c.parallel = parallel; // a flag cannot blend: the left key frame's holds
  return c;
}

// Rigid object matrices as a rotation and a translation; nothing otherwise.
std::optional<Track<3>> rigidTrack(const Mat4& m) {
  const Mat3 a = linearPart(m);
  if (!isAffine(m, 1e-9) || !isOrthonormal(a, 1e-9) || !(glm::determinant(a) > 0.0)) {
    return std::nullopt;
  }
  const Vec3 t = translationPart(m);
  return Track<3>{renormalize(glm::quat_cast(a)), {t.x, t.y, t.z}};
}

Mat4 matrixFromTrack(const Track<3>& k) {
  // (9.3) for the linear part.
  return affine(quatToMatrix(k.q), Vec3(k.v[0], k.v[1], k.v[2]));
}

template <std::size_t N> Numbers<N> lerp(const Numbers<N>& a, const Numbers<N>& b, double u) {
  Numbers<N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    out[i] = a[i] + u * (b[i] - a[i]);
  }
  return out;
}

template <std::size_t N> Track<N> linearTrack(const Track<N>& a, const Track<N>& b, double u) {
  return {slerpShortest(a.q, b.q, u), lerp(a.v, b.v, u)};
}

// The numbers' counterpart of keyTangent: non-uniform Catmull-Rom.
template <std::size_t N>
Numbers<N> numberTangent(const Numbers<N>& p, const std::optional<Numbers<N>>& prev, double hPrev,
                         const std::optional<Numbers<N>>& next, double hNext) {
  Numbers<N> m{};
  const bool hasPrev = prev.has_value() && hPrev > 0.0;
  const bool hasNext = next.has_value() && hNext > 0.0;
  for (std::size_t i = 0; i < N; ++i) {
    if (hasPrev && hasNext) {
      m[i] = ((*next)[i] - (*prev)[i]) / (hPrev + hNext);
    } else if (hasNext) {
      m[i] = ((*next)[i] - p[i]) / hNext;
    } else if (hasPrev) {
      m[i] = (p[i] - (*prev)[i]) / hPrev;
    }
  }
  return m;
}

template <std::size_t N> std::optional<Quat> rotationOf(const std::optional<Track<N>>& k) {
  return k ? std::optional<Quat>(k->q) : std::nullopt;
}
template <std::size_t N> std::optional<Numbers<N>> numbersOf(const std::optional<Track<N>>& k) {
  return k ? std::optional<Numbers<N>>(k->v) : std::nullopt;
}

// The smooth segment a -> b of duration h; `before` precedes a by hBefore,
// `after` follows b by hAfter (absent: that key is an end of the curve).
template <std::size_t N>
Track<N> smoothTrack(const std::optional<Track<N>>& before, double hBefore, const Track<N>& a,
                     const Track<N>& b, const std::optional<Track<N>>& after, double hAfter,
                     double h, double u) {
  const Vec3 va = keyTangent(a.q, rotationOf(before), hBefore, b.q, h);
  const Vec3 vb = keyTangent(b.q, a.q, h, rotationOf(after), hAfter);
  // Shortest arc: b's quaternion on a's side; the tangents do not depend on sign.
  const Quat qb = quatDot(a.q, b.q) < 0.0 ? Quat(-b.q.w, -b.q.x, -b.q.y, -b.q.z) : b.q;
  const Quat ca = squadOutgoingControl(a.q, qb, va, h);
  const Quat cb = squadIncomingControl(a.q, qb, vb, h);

  const Numbers<N> ma = numberTangent(a.v, numbersOf(before), hBefore, std::optional(b.v), h);
  const Numbers<N> mb = numberTangent(b.v, std::optional(a.v), h, numbersOf(after), hAfter);
  // Cubic Hermite basis; the tangents are per second, u per segment, hence h.
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2,
               h11 = u3 - u2;
  Track<N> out{squad(a.q, ca, cb, qb, u), {}};
  for (std::size_t i = 0; i < N; ++i) {
    out.v[i] = h00 * a.v[i] + h10 * h * ma[i] + h01 * b.v[i] + h11 * h * mb[i];
  }
  return out;
}

bool keysClip(const Session& s) {
  return keysSectionPlane(s);
}

// A key frame's plane in a session that keys planes: its own, or off.
std::optional<SectionPlane> clipAt(const Session& s, const Keyframe& k) {
  if (k.clip) {
    return k.clip;
  }
  return keysClip(s) ? std::optional(SectionPlane{}) : std::nullopt;
}

// A key frame's data time: its own; else the one before it holds (the
// first key frames without one take the first that has one); unset when
// no key frame has one.
std::optional<double> dataTimeAt(const Session& s, const Keyframe& k) {
  const auto& ks = s.keyframes;
  const auto i = static_cast<std::size_t>(&k - ks.data());
  for (std::size_t j = i + 1; j-- > 0;) {
    if (ks[j].dataTime) {
      return ks[j].dataTime;
    }
  }
  for (std::size_t j = i + 1; j < ks.size(); ++j) {
    if (ks[j].dataTime) {
      return ks[j].dataTime;
    }
  }
  return std::nullopt;
}

SessionSample keySample(const Session& s, const Keyframe& k) {
  return {k.camera, k.objects, clipAt(s, k), dataTimeAt(s, k)};
}

// The plane over a segment: interpolated between two keyed planes; a plane
// keyed on one side only is held (it does not slide towards a default).
std::optional<SectionPlane> clipOver(const Session& s, const Keyframe& a, const Keyframe& b,
                                     double e) {
  if (a.clip && b.clip) {
    return interpolatePlane(*a.clip, *b.clip, e);
  }
  return clipAt(s, a);
}

Mat4 entrywiseLerp(const Mat4& a, const Mat4& b, double u) {
  Mat4 m;
  for (int c = 0; c < 4; ++c) {
    m[c] = a[c] + u * (b[c] - a[c]);
  }
  return m;
}

// Object `id` at key k as a rigid track, if k has it rigidly.
std::optional<Track<3>> objectAt(const Session& s, const std::optional<Span>& span, std::size_t k,
                                 ObjectId id) {
  if (!flows(s, span)) {
    return std::nullopt;
  }
  const auto& objects = s.keyframes[k].objects;
  const auto it = objects.find(id);
  return it == objects.end() ? std::nullopt : rigidTrack(it->second);
}

SessionSample sampleSpan(const Session& s, const Span& span, double u) {
  const Keyframe& a = s.keyframes[span.from];
  const Keyframe& b = s.keyframes[span.to];
  if (a.interpolation == Interpolation::Constant) {
    return keySample(s, a);
  }
  const double e = easeParameter(a.ease, u);
  const bool smooth = a.interpolation == Interpolation::Smooth;
  const auto before = spanTo(s, span.from);
  const auto after = spanFrom(s, span.to);
  const double hBefore = before ? before->duration : 0.0;
  const double hAfter = after ? after->duration : 0.0;

  SessionSample out;
  out.clip = clipOver(s, a, b, e);
  // Data time moves linearly over the segment, with its easing (issue 31).
  const std::optional<double> da = dataTimeAt(s, a), db = dataTimeAt(s, b);
  if (da && db) {
    out.dataTime = *da + e * (*db - *da);
  }
  const CameraTrack ca = cameraTrack(a.camera), cb = cameraTrack(b.camera);
  if (smooth) {
    const auto pre = flows(s, before) ? std::optional(cameraTrack(s.keyframes[before->from].camera))
                                      : std::nullopt;
    const auto post =
        flows(s, after) ? std::optional(cameraTrack(s.keyframes[after->to].camera)) : std::nullopt;
    out.camera = cameraFromTrack(smoothTrack(pre, hBefore, ca, cb, post, hAfter, span.duration, e),
                                 a.camera.parallel);
  } else {
    out.camera = cameraFromTrack(linearTrack(ca, cb, e), a.camera.parallel);
  }

  for (const auto& [id, ma] : a.objects) {
    const auto itb = b.objects.find(id);
    if (itb == b.objects.end()) {
      out.objects[id] = ma; // not keyed at the segment's end: held
      continue;
    }
    const auto ra = rigidTrack(ma), rb = rigidTrack(itb->second);
    if (!ra || !rb) {
      // Scale or shear: no rotation to slerp, so every entry moves linearly.
      out.objects[id] = entrywiseLerp(ma, itb->second, e);
    } else if (smooth) {
      const auto pre = before ? objectAt(s, before, before->from, id) : std::nullopt;
      const auto post = after ? objectAt(s, after, after->to, id) : std::nullopt;
      out.objects[id] =
          matrixFromTrack(smoothTrack(pre, hBefore, *ra, *rb, post, hAfter, span.duration, e));
    } else {
      out.objects[id] = matrixFromTrack(linearTrack(*ra, *rb, e));
    }
  }
  return out;
}

// x mod p in [0, p).
double wrap(double x, double p) {
  double r = std::fmod(x, p);
  if (r < 0.0) {
    r += p;
  }
  return r >= p ? 0.0 : r; // r += p can round up to p
}

} // namespace

bool keysSectionPlane(const Session& s) {
  return std::any_of(s.keyframes.begin(), s.keyframes.end(),
                     [](const Keyframe& k) { return k.clip.has_value(); });
}

double sessionDuration(const Session& s) {
  if (s.keyframes.empty()) {
    return 0.0;
  }
  const double span = s.keyframes.back().time - s.keyframes.front().time;
  return s.closed ? span + closingSegmentDuration(s) : span;
}

double localTime(const Session& s, double playbackTime) {
  const double t0 = s.keyframes.empty() ? 0.0 : s.keyframes.front().time;
  const double d = sessionDuration(s);
  if (!(d > 0.0) || !std::isfinite(playbackTime)) {
    return t0;
  }
  switch (s.cycle) {
  case CycleMode::Once:
    return t0 + std::clamp(playbackTime, 0.0, d);
  case CycleMode::Repeat:
    return t0 + wrap(playbackTime, d);
  case CycleMode::PingPong: {
    const double m = wrap(playbackTime, 2.0 * d);
    return t0 + (m <= d ? m : 2.0 * d - m);
  }
  }
  return t0;
}

double easeParameter(Ease ease, double u) {
  u = std::clamp(u, 0.0, 1.0);
  // Cubic Hermite reparameterisations e(0) = 0, e(1) = 1 with e'(0), e'(1) in
  // {0, 1}: a zero slope brings the motion to rest at that end, a unit slope
  // keeps the curve's own velocity there.
  switch (ease) {
  case Ease::None:
    return u;
  case Ease::In: // e'(0) = 0, e'(1) = 1
    return u * u * (2.0 - u);
  case Ease::Out: // e'(0) = 1, e'(1) = 0
    return u * (1.0 + u - u * u);
  case Ease::InOut: // smoothstep, e'(0) = e'(1) = 0
    return u * u * (3.0 - 2.0 * u);
  }
  return u;
}

SessionSample sample(const Session& s, double time) {
  const auto& ks = s.keyframes;
  if (ks.empty()) {
    throw std::invalid_argument("sample: the session has no key frames");
  }
  if (!std::isfinite(time)) {
    throw std::invalid_argument("sample: the time must be finite");
  }
  const auto byTime = [](const Keyframe& a, const Keyframe& b) {
    return a.time < b.time;
  };
  if (!std::is_sorted(ks.begin(), ks.end(), byTime)) {
    throw std::invalid_argument("sample: the key frames are not in time order");
  }
  const double t0 = ks.front().time;
  if (s.closed) {
    const double period = sessionDuration(s);
    // Only times outside one period move, so a key frame's own time stays exact.
    if (period > 0.0 && (time < t0 || time >= t0 + period)) {
      time = t0 + wrap(time - t0, period);
    }
  }
  if (time < t0) {
    return keySample(s, ks.front());
  }
  // The last key frame at or before `time`: of equal times the later one.
  const auto it = std::upper_bound(ks.begin(), ks.end(), time,
                                   [](double t, const Keyframe& k) { return t < k.time; });
  const auto i = static_cast<std::size_t>(it - ks.begin()) - 1;
  if (ks[i].time == time) {
    return keySample(s, ks[i]); // exact, not recomputed through the curve
  }
  const auto span = spanFrom(s, i);
  if (!span || !(span->duration > 0.0)) {
    return keySample(s, ks[i]); // after the end of an open session
  }
  const double u = std::clamp((time - span->start) / span->duration, 0.0, 1.0);
  return sampleSpan(s, *span, u);
}

CameraState sampleCamera(const Session& s, double time) {
  return sample(s, time).camera;
}

std::map<ObjectId, Mat4> sampleObjects(const Session& s, double time) {
  return sample(s, time).objects;
}

} // namespace qv
