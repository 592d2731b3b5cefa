// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The interval a colouring maps values over, and what the colour bar needs
// to know of it: how it was chosen, whether values lie beyond its ends, and
// whether the values are a few categories. A plain value: the standard
// library only.
#include <cstddef>
#include <vector>

namespace qv {

struct ColorScale {
  enum class Kind { Fixed, Full, Percentile };
  double min = 0.0, max = 1.0;
  bool log = false;
  bool valid = false; // false: no value (or, with log, no positive value) to map
  Kind kind = Kind::Full;
  // Some mapped values lie below / above the range: they take the end
  // colours, and the colour bar marks that end as clipped.
  bool clippedBelow = false, clippedAbove = false;
  // A few distinct whole numbers (a material id): the bar shows one swatch
  // per value instead of a continuous ramp. Empty otherwise.
  std::vector<double> categories;
};

inline constexpr double kLowPercentile = 0.01, kHighPercentile = 0.99;
// Tails are extreme when the 1st-99th percentile spans less than this share
// of the whole range (in log10 on a log scale).
inline constexpr double kExtremeTailShare = 0.25;
// At most this many distinct whole values make a categorical bar.
inline constexpr std::size_t kMaxCategories = 16;

// "fixed", "full range", "1st-99th percentile": for the dock, --info and --dump-state.
const char* colorScaleKindName(ColorScale::Kind kind);

} // namespace qv
