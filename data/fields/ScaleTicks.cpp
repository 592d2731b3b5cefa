// SPDX-License-Identifier: BSD-3-Clause
#include "fields/ScaleTicks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace qv {
namespace {

// Far from 1, numbers read better as 2.5e+06 than as 2500000.
bool scientific(double v) {
  const double a = std::fabs(v);
  return a != 0.0 && (a >= 1e5 || a < 1e-3);
}

// "2.50" -> "2.5", "200.0" -> "200", "1.50e+06" -> "1.5e+06".
std::string trimZeros(std::string s) {
  const std::size_t e = s.find('e');
  std::string exponent = e == std::string::npos ? std::string() : s.substr(e);
  std::string mantissa = e == std::string::npos ? s : s.substr(0, e);
  if (mantissa.find('.') != std::string::npos) {
    while (!mantissa.empty() && mantissa.back() == '0') {
      mantissa.pop_back();
    }
    if (!mantissa.empty() && mantissa.back() == '.') {
      mantissa.pop_back();
    }
  }
  s = mantissa + exponent;
  return s == "-0" ? std::string("0") : s;
}

// The decimals a multiple of `step` needs (0.25: 2, 5: 0), at most 12.
int decimalsFor(double step) {
  for (int d = 0; d < 12; ++d) {
    const double scaled = step * std::pow(10.0, d);
    if (std::fabs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) {
      return d;
    }
  }
  return 12;
}

// Multiples of `step` in [lo, hi].
int multiplesIn(double lo, double hi, double step) {
  return static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
}

// The finest of 1, 2, 2.5 and 5 times a power of ten with at most maxTicks
// multiples in [lo, hi].
double niceStep(double lo, double hi, int maxTicks) {
  const double rough = (hi - lo) / std::max(1, maxTicks);
  double magnitude = std::pow(10.0, std::floor(std::log10(rough)) - 1.0);
  for (int guard = 0; guard < 8; ++guard, magnitude *= 10.0) {
    for (const double m : {1.0, 2.0, 2.5, 5.0}) {
      if (multiplesIn(lo, hi, m * magnitude) <= maxTicks) {
        return m * magnitude;
      }
    }
  }
  return hi - lo;
}

// Nice values in [lo, hi], and the step between them.
std::vector<double> linearValues(double lo, double hi, int maxTicks, double& step) {
  step = niceStep(lo, hi, std::max(1, maxTicks));
  std::vector<double> out;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first; k * step <= hi + 1e-9 * step; k += 1.0) {
    const double v = k * step;
    out.push_back(std::fabs(v) < 1e-12 * step ? 0.0 : v);
    if (out.size() > 1000) {
      break; // a degenerate scale: never more than this
    }
  }
  return out;
}

} // namespace

std::string tickLabel(double value, double step) {
  char buf[64];
  if (step > 0.0 && std::isfinite(step) && !scientific(value) && !scientific(step)) {
    std::snprintf(buf, sizeof buf, "%.*f", decimalsFor(step), value);
  } else if (step > 0.0 && std::isfinite(step) && scientific(value)) {
    // As many significant digits as the step resolves at this magnitude.
    const int digits = std::clamp(
        static_cast<int>(std::floor(std::log10(std::fabs(value))) - std::floor(std::log10(step))),
        0, 6);
    std::snprintf(buf, sizeof buf, "%.*e", digits, value);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g", value);
  }
  return trimZeros(buf);
}

std::string endLabel(double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, scientific(value) ? "%.2e" : "%.3g", value);
  return trimZeros(buf);
}

std::vector<ScaleTick> scaleTicks(const ColorScale& s, int maxTicks) {
  std::vector<ScaleTick> ticks;
  if (!s.valid || !(s.min < s.max) || !std::isfinite(s.min) || !std::isfinite(s.max) ||
      maxTicks < 1 || (s.log && !(s.min > 0.0))) {
    return ticks;
  }
  if (!s.log) {
    double step = 0.0;
    for (const double v : linearValues(s.min, s.max, maxTicks, step)) {
      ticks.push_back({v, (v - s.min) / (s.max - s.min), tickLabel(v, step)});
    }
    return ticks;
  }
  const double lo = std::log10(s.min), hi = std::log10(s.max);
  const auto at = [&](double v) {
    return (std::log10(v) - lo) / (hi - lo);
  };
  const int first = static_cast<int>(std::ceil(lo - 1e-9));
  const int last = static_cast<int>(std::floor(hi + 1e-9));
  const int decades = last - first + 1;
  std::vector<double> values;
  if (decades >= 2) {
    // Every decade, or every k-th when there are more than fit.
    const int stride = std::max(1, (decades + maxTicks - 1) / maxTicks);
    for (int d = first; d <= last; d += stride) {
      values.push_back(std::pow(10.0, d));
    }
  }
  {
    // Few decades: 2 and 5 between them (1-2-5) when they fit, as a log
    // axis is labelled.
    std::vector<double> more;
    for (int d = first - 1; d <= last; ++d) {
      for (const double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, d);
        if (v >= s.min * (1.0 - 1e-9) && v <= s.max * (1.0 + 1e-9)) {
          more.push_back(v);
        }
      }
    }
    if (static_cast<int>(more.size()) <= maxTicks) {
      values = more;
    }
  }
  if (values.size() < 2) {
    // Within a decade: linear nice values, placed on the log scale.
    double step = 0.0;
    for (const double v : linearValues(s.min, s.max, maxTicks, step)) {
      if (v > 0.0) {
        ticks.push_back({v, at(v), tickLabel(v, step)});
      }
    }
    return ticks;
  }
  std::sort(values.begin(), values.end());
  for (const double v : values) {
    ticks.push_back({v, std::clamp(at(v), 0.0, 1.0), tickLabel(v, v)});
  }
  return ticks;
}

} // namespace qv
