// SPDX-License-Identifier: BSD-3-Clause
#include "series/SeriesRange.h"

#include "meshio/MeshLoader.h"

#include <algorithm>

namespace qv {

FieldRange rangeOverSteps(const SeriesListing& listing, const std::string& array, int component,
                          const std::function<bool()>& cancelled) {
  FieldRange out;
  for (const SeriesStep& s : listing.steps) {
    if (cancelled && cancelled()) {
      break;
    }
    if (!s.problem.empty()) {
      continue;
    }
    const LoadedMesh m = loadMesh(s.file);
    const FieldArray* f = findField(m.fields, array);
    if (f == nullptr) {
      continue;
    }
    const FieldRange r = fieldRange(*f, component);
    if (!r.valid()) {
      continue;
    }
    if (!out.valid()) {
      out = r;
      continue;
    }
    out.mean = (out.mean * out.finite + r.mean * r.finite) / (out.finite + r.finite);
    out.min = std::min(out.min, r.min);
    out.max = std::max(out.max, r.max);
    out.finite += r.finite;
    out.nonFinite += r.nonFinite;
  }
  return out;
}

} // namespace qv
