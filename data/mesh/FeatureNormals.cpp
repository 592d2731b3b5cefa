// SPDX-License-Identifier: BSD-3-Clause
#include "mesh/FeatureNormals.h"

#include "mesh/TwoHalves.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace qv {
namespace {

// Vertices from this many up are split in two halves.
constexpr std::size_t kHalvesFrom = 100'000;
// Faces sharing one edge at a vertex are compared pairwise up to this many
// (a non-manifold edge of thousands of faces would cost their square);
// beyond it each is compared with the next only.
constexpr std::size_t kAllPairsUpTo = 16;

// The corners around each vertex: corner positions (into faces.corners),
// vertex v's are at[first[v] .. first[v + 1]).
struct Incidence {
  std::vector<std::uint32_t> first;
  std::vector<std::uint32_t> at;
  std::vector<std::uint32_t> faceOf; // corner position -> face (polygons only)
};

// Only the vertices `wanted` flags get their corners (all when it is empty).
Incidence incidence(std::size_t nv, const FaceCorners& faces, std::size_t corners,
                    const std::vector<unsigned char>& wanted) {
  Incidence inc;
  inc.first.assign(nv + 1, 0);
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint32_t v = faces.corners[c];
    if (v < nv && (wanted.empty() || wanted[v])) {
      ++inc.first[v + 1];
    }
  }
  for (std::size_t v = 0; v < nv; ++v) {
    inc.first[v + 1] += inc.first[v];
  }
  inc.at.resize(inc.first[nv]);
  std::vector<std::uint32_t> fill(inc.first.begin(), inc.first.end() - 1);
  for (std::size_t c = 0; c < corners; ++c) {
    const std::uint32_t v = faces.corners[c];
    if (v < nv && (wanted.empty() || wanted[v])) {
      inc.at[fill[v]++] = static_cast<std::uint32_t>(c);
    }
  }
  if (faces.offsets != nullptr) {
    inc.faceOf.resize(corners);
    for (std::size_t f = 0; f < faces.faces; ++f) {
      std::fill(inc.faceOf.begin() + static_cast<std::ptrdiff_t>(faces.offsets[f]),
                inc.faceOf.begin() + static_cast<std::ptrdiff_t>(faces.offsets[f + 1]),
                static_cast<std::uint32_t>(f));
    }
  }
  return inc;
}

// The vertices that may lie on a crease. A vertex whose faces all lie within
// half the angle of its smooth normal is one fan: any two of its faces differ
// by at most the angle. (Strictly, a non-manifold vertex, two fans touching
// at a point, would be two fans of alike normals; drawing it once looks the
// same.) Only the others are worth the fan search, which on a smooth surface
// leaves none: the split then costs one pass over the faces.
std::vector<unsigned char> creaseCandidates(std::size_t nv, const FaceCorners& faces,
                                            const FlatNormals& flat, float cosHalf, bool& any) {
  std::vector<unsigned char> lower(nv, 0), upper;
  auto mark = [&](std::size_t begin, std::size_t end, std::vector<unsigned char>& out) {
    for (std::size_t f = begin; f < end; ++f) {
      const float* n = flat.face.data() + 3 * f;
      const std::size_t b = faces.offsets ? faces.offsets[f] : 3 * f;
      const std::size_t e = faces.offsets ? faces.offsets[f + 1] : 3 * f + 3;
      for (std::size_t c = b; c < e; ++c) {
        const std::uint32_t v = faces.corners[c];
        if (v >= nv) {
          continue;
        }
        const float* m = flat.vertex.data() + 3 * std::size_t(v);
        if (n[0] * m[0] + n[1] * m[1] + n[2] * m[2] < cosHalf) {
          out[v] = 1;
        }
      }
    }
  };
  const std::size_t nf = faces.faces;
  if (nf < 2 * kHalvesFrom) {
    mark(0, nf, lower);
  } else {
    upper.assign(nv, 0);
    runBothHalves([&] { mark(0, nf / 2, lower); }, [&] { mark(nf / 2, nf, upper); });
    for (std::size_t v = 0; v < nv; ++v) {
      lower[v] |= upper[v];
    }
  }
  any = std::find(lower.begin(), lower.end(), 1) != lower.end();
  return lower;
}

// One corner at the vertex: its face and the face's neighbours of the vertex.
struct Corner {
  std::uint32_t position, face, prev, next;
};

Corner cornerAt(const FaceCorners& faces, const Incidence& inc, std::uint32_t c) {
  std::size_t begin = 0, n = 3;
  std::uint32_t f = 0;
  if (faces.offsets == nullptr) {
    f = c / 3;
    begin = 3 * std::size_t(f);
  } else {
    f = inc.faceOf[c];
    begin = faces.offsets[f];
    n = faces.offsets[f + 1] - begin;
  }
  const std::size_t k = c - begin;
  return {c, f, faces.corners[begin + (k + n - 1) % n], faces.corners[begin + (k + 1) % n]};
}

struct HalfResult {
  std::vector<std::uint32_t> copies;
  std::vector<float> copyNormals;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> repoint;   // corner, copy (in this half)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> fanNormal; // vertex, its first fan's normal
  std::vector<float> fanNormals;
  std::vector<std::uint32_t> edges;
};

class Splitter {
public:
  Splitter(std::size_t nv, const FaceCorners& faces, const Incidence& inc,
           const std::vector<float>& faceNormals, float cosLimit, bool wantEdges)
      : nv_(nv), faces_(faces), inc_(inc), fn_(faceNormals), cos_(cosLimit), wantEdges_(wantEdges) {
  }

  void run(std::size_t begin, std::size_t end, HalfResult& out) {
    for (std::size_t v = begin; v < end; ++v) {
      vertex(static_cast<std::uint32_t>(v), out);
    }
  }

private:
  const float* normal(std::uint32_t face) const { return fn_.data() + 3 * std::size_t(face); }
  bool joins(std::uint32_t f, std::uint32_t g) const {
    const float* a = normal(f);
    const float* b = normal(g);
    const bool flat = (a[0] == 0.0f && a[1] == 0.0f && a[2] == 0.0f) ||
                      (b[0] == 0.0f && b[1] == 0.0f && b[2] == 0.0f);
    // A degenerate face has no direction to differ by: it splits nothing.
    return flat || a[0] * b[0] + a[1] * b[1] + a[2] * b[2] >= cos_;
  }
  std::uint32_t root(std::uint32_t i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  void unite(std::uint32_t i, std::uint32_t j) {
    i = root(i);
    j = root(j);
    if (i != j) {
      parent_[std::max(i, j)] = std::min(i, j); // the lower index roots: fan 0 holds corner 0
    }
  }

  void vertex(std::uint32_t v, HalfResult& out) {
    const std::uint32_t b = inc_.first[v], e = inc_.first[v + 1];
    const std::uint32_t k = e - b;
    if (k == 0) {
      return;
    }
    local_.clear();
    ends_.clear();
    parent_.resize(k);
    for (std::uint32_t i = 0; i < k; ++i) {
      const Corner c = cornerAt(faces_, inc_, inc_.at[b + i]);
      local_.push_back(c);
      parent_[i] = i;
      if (c.prev != v && c.prev < nv_) {
        ends_.emplace_back(c.prev, i);
      }
      if (c.next != v && c.next < nv_ && c.next != c.prev) {
        ends_.emplace_back(c.next, i);
      }
    }
    std::sort(ends_.begin(), ends_.end());
    for (std::size_t r = 0; r < ends_.size();) {
      std::size_t s = r + 1;
      while (s < ends_.size() && ends_[s].first == ends_[r].first) {
        ++s;
      }
      const std::uint32_t w = ends_[r].first;
      bool sharp = s - r != 2; // a boundary or a non-manifold edge
      for (std::size_t i = r; i < s; ++i) {
        const std::size_t last = s - r <= kAllPairsUpTo ? s : std::min(s, i + 2);
        for (std::size_t j = i + 1; j < last; ++j) {
          const std::uint32_t fi = local_[ends_[i].second].face;
          const std::uint32_t fj = local_[ends_[j].second].face;
          if (fi == fj) {
            continue;
          }
          if (joins(fi, fj)) {
            unite(ends_[i].second, ends_[j].second);
          } else {
            sharp = true;
          }
        }
      }
      if (wantEdges_ && sharp && v < w) {
        out.edges.push_back(v);
        out.edges.push_back(w);
      }
      r = s;
    }
    // Fans in the order of their lowest corner: fan 0 keeps the vertex.
    fanOf_.assign(k, std::numeric_limits<std::uint32_t>::max());
    std::uint32_t fans = 0;
    for (std::uint32_t i = 0; i < k; ++i) {
      const std::uint32_t r = root(i);
      if (fanOf_[r] == std::numeric_limits<std::uint32_t>::max()) {
        fanOf_[r] = fans++;
      }
      fanOf_[i] = fanOf_[r];
    }
    if (fans == 1) {
      return; // the smooth normal stands
    }
    sums_.assign(3 * std::size_t(fans), 0.0f);
    for (std::uint32_t i = 0; i < k; ++i) {
      const float* n = normal(local_[i].face);
      float* s = sums_.data() + 3 * std::size_t(fanOf_[i]);
      s[0] += n[0];
      s[1] += n[1];
      s[2] += n[2];
    }
    for (std::uint32_t g = 0; g < fans; ++g) {
      float* s = sums_.data() + 3 * std::size_t(g);
      const float len = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
      const float inv = len > 0.0f && std::isfinite(len) ? 1.0f / len : 0.0f;
      for (int c = 0; c < 3; ++c) {
        s[c] = inv > 0.0f ? s[c] * inv : 0.0f;
      }
    }
    out.fanNormal.emplace_back(v, static_cast<std::uint32_t>(out.fanNormals.size() / 3));
    out.fanNormals.insert(out.fanNormals.end(), sums_.begin(), sums_.begin() + 3);
    const auto firstCopy = static_cast<std::uint32_t>(out.copies.size());
    for (std::uint32_t g = 1; g < fans; ++g) {
      out.copies.push_back(v);
      out.copyNormals.insert(out.copyNormals.end(), sums_.begin() + 3 * g,
                             sums_.begin() + 3 * g + 3);
    }
    for (std::uint32_t i = 0; i < k; ++i) {
      if (fanOf_[i] != 0) {
        out.repoint.emplace_back(local_[i].position, firstCopy + fanOf_[i] - 1);
      }
    }
  }

  std::size_t nv_;
  const FaceCorners& faces_;
  const Incidence& inc_;
  const std::vector<float>& fn_;
  float cos_;
  bool wantEdges_;
  // Scratch, reused from vertex to vertex.
  std::vector<Corner> local_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ends_; // neighbour, local corner
  std::vector<std::uint32_t> parent_, fanOf_;
  std::vector<float> sums_;
};

} // namespace

FeatureSplit splitAtFeatures(const float* points, std::size_t nv, const FaceCorners& faces,
                             double featureAngle, bool wantEdges) {
  FeatureSplit out;
  const bool smooth = !(featureAngle < kSmoothFeatureAngle);
  const std::size_t corners =
      faces.offsets == nullptr ? 3 * faces.faces : (faces.faces ? faces.offsets[faces.faces] : 0);
  // Corner positions are held in 32 bits (4G corners, far past what is drawn).
  const bool fits = corners < std::numeric_limits<std::uint32_t>::max() &&
                    nv < std::numeric_limits<std::uint32_t>::max();
  if ((smooth && !wantEdges) || !fits) {
    out.normals = computeFlatNormals(points, nv, faces, false).vertex;
    return out;
  }
  FlatNormals flat = computeFlatNormals(points, nv, faces, true);
  const double radians =
      std::min(featureAngle, kSmoothFeatureAngle) * 3.14159265358979323846 / 180.0;
  // Smooth but edges wanted: only boundary and non-manifold edges are sharp.
  const float cosLimit = smooth ? -2.0f : static_cast<float>(std::cos(radians));
  // Edges need every vertex looked at (a boundary is no crease).
  std::vector<unsigned char> candidates;
  if (!wantEdges) {
    bool any = false;
    candidates = creaseCandidates(nv, faces, flat, static_cast<float>(std::cos(radians / 2)), any);
    if (!any) {
      out.normals = std::move(flat.vertex);
      return out;
    }
  }
  out.normals = std::move(flat.vertex); // the fans' normals overwrite the crease vertices
  const Incidence inc = incidence(nv, faces, corners, candidates);
  HalfResult lower, upper;
  if (nv < kHalvesFrom) {
    Splitter(nv, faces, inc, flat.face, cosLimit, wantEdges).run(0, nv, lower);
  } else {
    Splitter a(nv, faces, inc, flat.face, cosLimit, wantEdges);
    Splitter b(nv, faces, inc, flat.face, cosLimit, wantEdges);
    runBothHalves([&] { a.run(0, nv / 2, lower); }, [&] { b.run(nv / 2, nv, upper); });
  }
  const std::size_t copies = lower.copies.size() + upper.copies.size();
  out.normals.reserve(out.normals.size() + 3 * copies);
  out.copies.reserve(copies);
  if (copies > 0) {
    out.corners.assign(faces.corners, faces.corners + corners);
  }
  std::size_t base = nv;
  for (HalfResult* h : {&lower, &upper}) {
    for (const auto& [v, at] : h->fanNormal) {
      out.creased.push_back(v);
      std::copy_n(h->fanNormals.begin() + 3 * std::size_t(at), 3,
                  out.normals.begin() + 3 * std::size_t(v));
    }
    out.copies.insert(out.copies.end(), h->copies.begin(), h->copies.end());
    out.normals.insert(out.normals.end(), h->copyNormals.begin(), h->copyNormals.end());
    for (const auto& [corner, copy] : h->repoint) {
      out.corners[corner] = static_cast<std::uint32_t>(base + copy);
    }
    base += h->copies.size();
    out.edges.insert(out.edges.end(), h->edges.begin(), h->edges.end());
  }
  return out;
}

} // namespace qv
