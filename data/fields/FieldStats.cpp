// SPDX-License-Identifier: BSD-3-Clause
#include "fields/FieldStats.h"

#include <cmath>

namespace qv {

double fieldValue(const FieldArray& f, std::size_t tuple, int component) {
  if (f.components == 1) {
    return f.values[tuple];
  }
  if (component >= 0) {
    return f.at(tuple, component);
  }
  double sum = 0.0;
  for (int c = 0; c < f.components; ++c) {
    const double v = f.at(tuple, c);
    sum += v * v;
  }
  return std::sqrt(sum);
}

std::string componentName(int components, int component) {
  if (component < 0) {
    return "Magnitude";
  }
  if (components <= 3) {
    return std::string(1, static_cast<char>('X' + component));
  }
  return std::to_string(component);
}

FieldRange fieldRange(const FieldArray& f, int component) {
  FieldRange r;
  double sum = 0.0;
  const std::size_t n = f.tuples();
  for (std::size_t i = 0; i < n; ++i) {
    const double v = fieldValue(f, i, component);
    if (!std::isfinite(v)) {
      ++r.nonFinite;
      continue;
    }
    if (r.finite == 0) {
      r.min = r.max = v;
    } else {
      r.min = std::min(r.min, v);
      r.max = std::max(r.max, v);
    }
    sum += v;
    ++r.finite;
  }
  r.mean = r.finite > 0 ? sum / static_cast<double>(r.finite) : 0.0;
  return r;
}

std::vector<FieldSummary> summarizeFields(const FieldList& fields) {
  std::vector<FieldSummary> out;
  out.reserve(fields.size());
  for (const FieldArray& f : fields) {
    FieldSummary s;
    s.name = f.name;
    s.association = f.association;
    s.components = f.components;
    s.range = fieldRange(f, kMagnitude);
    out.push_back(std::move(s));
  }
  return out;
}

namespace {
// A name for a one-line message: bytes outside printable ASCII as \xNN (a hostile
// file's property names may hold anything).
std::string printableName(const std::string& name) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  for (const unsigned char c : name) {
    if (c < 0x20 || c >= 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}
} // namespace

std::vector<std::string> nonFiniteWarnings(const FieldList& fields) {
  std::vector<std::string> out;
  for (const FieldArray& f : fields) {
    std::size_t bad = 0;
    for (const double v : f.values) {
      bad += std::isfinite(v) ? 0 : 1;
    }
    if (bad > 0) {
      out.push_back(std::string(associationName(f.association)) + " array '" +
                    printableName(f.name) + "' has " + std::to_string(bad) +
                    (bad == 1 ? " NaN or infinite value" : " NaN or infinite values") +
                    ": drawn in the NaN colour, left out of its range");
    }
  }
  return out;
}

} // namespace qv
