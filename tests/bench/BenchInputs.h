// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The benchmark inputs: a noisy height field on a regular grid, split into
// triangles, in three sizes. make_inputs writes it in every format; the
// benchmarks read the files back (or build the same grid in memory).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace qvbench {

struct GridSize {
  const char* name; // "100k", "1M", "5M": triangles
  int cols;         // cells along x
  int rows;         // cells along y
  std::size_t vertices() const {
    return static_cast<std::size_t>(cols + 1) * static_cast<std::size_t>(rows + 1);
  }
  std::size_t triangles() const {
    return 2 * static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  }
};

// Exactly 100 000, 1 000 000 and 5 000 000 triangles.
inline const std::vector<GridSize>& allSizes() {
  static const std::vector<GridSize> sizes = {
      {"100k", 250, 200}, {"1M", 800, 625}, {"5M", 2000, 1250}};
  return sizes;
}

inline const GridSize* findSize(const std::string& name) {
  for (const auto& s : allSizes()) {
    if (name == s.name) {
      return &s;
    }
  }
  return nullptr;
}

// A comma-separated list of size names ("100k,1M,5M").
inline std::vector<GridSize> parseSizes(const std::string& list) {
  std::vector<GridSize> out;
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = list.find(',', at);
    const std::string name =
        list.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    if (const GridSize* s = findSize(name)) {
      out.push_back(*s);
    }
    if (comma == std::string::npos) {
      break;
    }
    at = comma + 1;
  }
  return out;
}

// The sizes the benchmarks run: QUATVIEW_BENCH_SIZES, default all three.
inline std::vector<GridSize> enabledSizes() {
  const char* env = std::getenv("QUATVIEW_BENCH_SIZES");
  return parseSizes(env && *env ? env : "100k,1M,5M");
}

// Where the inputs are: QUATVIEW_BENCH_INPUTS, or the build folder's cache.
inline std::string inputDir() {
  const char* env = std::getenv("QUATVIEW_BENCH_INPUTS");
  if (env && *env) {
    return env;
  }
#ifdef QUATVIEW_BENCH_DEFAULT_INPUTS
  return QUATVIEW_BENCH_DEFAULT_INPUTS;
#else
  return "bench-inputs";
#endif
}

inline std::string inputPath(const std::string& dir, const GridSize& size, const std::string& ext) {
  return dir + "/grid-" + size.name + "." + ext;
}

// Deterministic noise in [-1, 1] (SplitMix64 of the index).
inline float noise(std::uint64_t i) {
  std::uint64_t z = i + 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<float>(static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0);
}

// Vertex (i, j), i along x in 0..cols, j along y in 0..rows: the height field
// spans [-a, a] x [-1, 1] with a = cols / rows, waves plus a little noise.
inline void gridPoint(const GridSize& g, int i, int j, float p[3]) {
  const double aspect = static_cast<double>(g.cols) / g.rows;
  const double x = (2.0 * i / g.cols - 1.0) * aspect;
  const double y = 2.0 * j / g.rows - 1.0;
  const std::uint64_t index = static_cast<std::uint64_t>(j) * (g.cols + 1) + i;
  const double z = 0.15 * std::sin(3.0 * x) * std::cos(2.0 * y) +
                   0.05 * std::sin(11.0 * x + 7.0 * y) + 0.004 * noise(index);
  p[0] = static_cast<float>(x);
  p[1] = static_cast<float>(y);
  p[2] = static_cast<float>(z);
}

// Triangle t (0 .. triangles()-1), counter-clockwise seen from +z, as vertex
// indices j * (cols + 1) + i.
inline void gridTriangle(const GridSize& g, std::size_t t, std::uint32_t v[3]) {
  const std::size_t cell = t / 2;
  const auto i = static_cast<std::uint32_t>(cell % static_cast<std::size_t>(g.cols));
  const auto j = static_cast<std::uint32_t>(cell / static_cast<std::size_t>(g.cols));
  const auto w = static_cast<std::uint32_t>(g.cols + 1);
  const std::uint32_t a = j * w + i, b = a + 1, c = a + w, d = c + 1;
  if (t % 2 == 0) {
    v[0] = a;
    v[1] = b;
    v[2] = d;
  } else {
    v[0] = a;
    v[1] = d;
    v[2] = c;
  }
}

// The whole grid as flat arrays (3 floats per vertex, 3 indices per triangle).
inline void gridArrays(const GridSize& g, std::vector<float>& points,
                       std::vector<std::uint32_t>& triangles) {
  points.resize(3 * g.vertices());
  for (int j = 0; j <= g.rows; ++j) {
    for (int i = 0; i <= g.cols; ++i) {
      gridPoint(g, i, j, &points[3 * (static_cast<std::size_t>(j) * (g.cols + 1) + i)]);
    }
  }
  triangles.resize(3 * g.triangles());
  for (std::size_t t = 0; t < g.triangles(); ++t) {
    gridTriangle(g, t, &triangles[3 * t]);
  }
}

// A closed wavy torus of the same triangle count as the grid of that size
// (cols x rows quads around and across the tube, each split in two): a
// surface with no boundary, curved everywhere, unlike the height field, and
// smooth (its noise is far below the spacing, so no edge is a feature edge
// at 30 degrees; the grid's noise, near its spacing, creases most of it).
inline void torusArrays(const GridSize& g, std::vector<float>& points,
                        std::vector<std::uint32_t>& triangles) {
  // The grid's cols x rows cells, with the last row and column wrapped.
  const auto around = static_cast<std::uint32_t>(g.cols);
  const auto across = static_cast<std::uint32_t>(g.rows);
  points.resize(3 * static_cast<std::size_t>(around) * across);
  constexpr double kTwoPi = 6.283185307179586;
  for (std::uint32_t j = 0; j < across; ++j) {
    for (std::uint32_t i = 0; i < around; ++i) {
      const double u = kTwoPi * i / around, v = kTwoPi * j / across;
      const double r = 0.35 + 0.04 * std::sin(7.0 * u) * std::cos(3.0 * v) +
                       0.00001 * noise(static_cast<std::uint64_t>(j) * around + i);
      float* p = &points[3 * (static_cast<std::size_t>(j) * around + i)];
      p[0] = static_cast<float>((1.0 + r * std::cos(v)) * std::cos(u));
      p[1] = static_cast<float>((1.0 + r * std::cos(v)) * std::sin(u));
      p[2] = static_cast<float>(r * std::sin(v));
    }
  }
  triangles.resize(3 * g.triangles());
  std::size_t t = 0;
  for (std::uint32_t j = 0; j < across; ++j) {
    for (std::uint32_t i = 0; i < around; ++i) {
      const std::uint32_t i1 = (i + 1) % around, j1 = (j + 1) % across;
      const std::uint32_t a = j * around + i, b = j * around + i1, c = j1 * around + i,
                          d = j1 * around + i1;
      const std::uint32_t tri[6] = {a, b, d, a, d, c};
      for (std::uint32_t k : tri) {
        triangles[t++] = k;
      }
    }
  }
}

inline std::string torusPath(const std::string& dir, const GridSize& size, const std::string& ext) {
  return dir + "/torus-" + size.name + "." + ext;
}

// The whole file, bytes as they are (the benchmarks' own inputs: no checks).
inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const auto size = std::filesystem::file_size(path);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  return bytes;
}

} // namespace qvbench
