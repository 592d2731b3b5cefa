// SPDX-License-Identifier: BSD-3-Clause
#include "fields/Coloring.h"

#include "fields/Colormap.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace qv {

std::string coloringProblem(const Coloring& c) {
  if (findColormap(c.colormap) == nullptr) {
    std::string names;
    for (const std::string& n : colormapNames()) {
      names += (names.empty() ? "" : ", ") + n;
    }
    return "unknown colormap '" + c.colormap + "' (there are " + names + ")";
  }
  if (c.range) {
    const double lo = (*c.range)[0], hi = (*c.range)[1];
    if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
      return "the range must be two finite numbers, the first smaller";
    }
    if (c.log && lo <= 0.0) {
      return "a log scale needs a range above zero";
    }
  }
  if (c.component < kMagnitude) {
    return "the component must be 0 or more, or the magnitude";
  }
  return {};
}

const char* autoRangeName(AutoRange mode) {
  switch (mode) {
  case AutoRange::Full:
    return "full";
  case AutoRange::Percentile:
    return "percentile";
  case AutoRange::Smart:
    break;
  }
  return "auto";
}

std::optional<AutoRange> autoRangeFromName(const std::string& name) {
  for (AutoRange m : {AutoRange::Smart, AutoRange::Full, AutoRange::Percentile}) {
    if (name == autoRangeName(m)) {
      return m;
    }
  }
  return std::nullopt;
}

const char* colorScaleKindName(ColorScale::Kind kind) {
  switch (kind) {
  case ColorScale::Kind::Fixed:
    return "fixed";
  case ColorScale::Kind::Percentile:
    return "1st-99th percentile";
  case ColorScale::Kind::Full:
    break;
  }
  return "full range";
}

namespace {

// The values a scale maps: finite, and positive for a log scale.
std::vector<double> mappedValues(const Coloring& c, const FieldArray& field) {
  std::vector<double> values;
  values.reserve(field.tuples());
  for (std::size_t i = 0; i < field.tuples(); ++i) {
    const double v = fieldValue(field, i, c.component);
    if (std::isfinite(v) && !(c.log && v <= 0.0)) {
      values.push_back(v);
    }
  }
  return values;
}

// The distinct values when there are a few and all are whole numbers.
std::vector<double> categoriesOf(const std::vector<double>& values) {
  std::vector<double> found;
  for (const double v : values) {
    if (v != std::floor(v) || std::fabs(v) > 1e15) {
      return {};
    }
    if (std::find(found.begin(), found.end(), v) == found.end()) {
      if (found.size() == kMaxCategories) {
        return {};
      }
      found.push_back(v);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

// The value at fraction q of the sorted values (nearest rank); reorders them.
double percentile(std::vector<double>& values, double q) {
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

} // namespace

ColorScale colorScale(const Coloring& c, const FieldArray& field) {
  ColorScale s;
  s.log = c.log;
  std::vector<double> values = mappedValues(c, field);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const double v : values) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  if (!c.log) {
    s.categories = categoriesOf(values);
  }
  if (c.range) {
    s.kind = ColorScale::Kind::Fixed;
    s.min = (*c.range)[0];
    s.max = (*c.range)[1];
    s.valid = true;
    s.clippedBelow = !values.empty() && lo < s.min;
    s.clippedAbove = !values.empty() && hi > s.max;
    return s;
  }
  if (!(lo <= hi)) {
    return s; // nothing to map: every value takes the NaN colour
  }
  if (lo == hi) {
    // One value: put it in the middle of the map (ParaView widens the same way).
    const double pad = c.log ? 0.0 : (lo == 0.0 ? 1.0 : std::fabs(lo) * 0.5);
    s.min = c.log ? lo / 2.0 : lo - pad;
    s.max = c.log ? lo * 2.0 : hi + pad;
    s.valid = true;
    return s;
  }
  s.min = lo;
  s.max = hi;
  s.valid = true;
  // Percentiles need values enough to have tails, and a categorical field
  // shows every category.
  constexpr std::size_t kMinValuesForPercentiles = 200;
  if (c.autoRange == AutoRange::Full || !s.categories.empty() ||
      values.size() < kMinValuesForPercentiles) {
    return s;
  }
  const double p0 = percentile(values, kLowPercentile);
  const double p1 = percentile(values, kHighPercentile);
  if (!(p0 < p1)) {
    return s; // most values are one: the whole range shows them apart
  }
  const auto span = [&](double a, double b) {
    return c.log ? std::log10(b) - std::log10(a) : b - a;
  };
  if (c.autoRange == AutoRange::Smart && span(p0, p1) >= kExtremeTailShare * span(lo, hi)) {
    return s; // tails of no consequence: the whole range
  }
  s.kind = ColorScale::Kind::Percentile;
  s.min = p0;
  s.max = p1;
  s.clippedBelow = lo < p0;
  s.clippedAbove = hi > p1;
  return s;
}

std::size_t valuesBeyond(const FieldArray& field, int component, const ColorScale& scale) {
  std::size_t n = 0;
  for (std::size_t i = 0; scale.valid && i < field.tuples(); ++i) {
    const double v = fieldValue(field, i, component);
    if (std::isfinite(v) && !(scale.log && v <= 0.0)) {
      n += (v < scale.min || v > scale.max) ? 1 : 0;
    }
  }
  return n;
}

std::string colorBarTitle(const Coloring& c, int components) {
  std::string title = c.array;
  if (components > 1) {
    title += " " + componentName(components, c.component);
  }
  if (c.log) {
    title += " (log)";
  }
  return title;
}

double scalePosition(const ColorScale& s, double v) {
  if (!s.valid || !std::isfinite(v) || (s.log && v <= 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  double t = s.log ? (std::log10(v) - std::log10(s.min)) / (std::log10(s.max) - std::log10(s.min))
                   : (v - s.min) / (s.max - s.min);
  return std::clamp(t, 0.0, 1.0);
}

} // namespace qv
