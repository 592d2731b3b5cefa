// SPDX-License-Identifier: BSD-3-Clause
#include "math/ViewPreset.h"

#include "math/TrackballMath.h"

#include <array>

namespace qv {
namespace {
struct PresetInfo {
  ViewPreset preset;
  const char* name;
  Vec3 eyeSide; // where the eye sits, seen from L
  Vec3 up;
};
const std::array<PresetInfo, 7> kPresets = {{
    {ViewPreset::PlusX, "+x", {1, 0, 0}, {0, 1, 0}},
    {ViewPreset::MinusX, "-x", {-1, 0, 0}, {0, 1, 0}},
    {ViewPreset::PlusY, "+y", {0, 1, 0}, {0, 0, -1}},
    {ViewPreset::MinusY, "-y", {0, -1, 0}, {0, 0, 1}},
    {ViewPreset::PlusZ, "+z", {0, 0, 1}, {0, 1, 0}},
    {ViewPreset::MinusZ, "-z", {0, 0, -1}, {0, 1, 0}},
    {ViewPreset::Isometric, "iso", {1, 1, 1}, {0, 1, 0}},
}};
const PresetInfo& info(ViewPreset p) {
  for (const auto& i : kPresets) {
    if (i.preset == p) {
      return i;
    }
  }
  return kPresets[4];
}
} // namespace

Quat presetOrientation(ViewPreset preset) {
  const PresetInfo& i = info(preset);
  return orientationLookingAlong(-i.eyeSide, i.up);
}

std::string_view presetName(ViewPreset preset) {
  return info(preset).name;
}

std::optional<ViewPreset> presetFromName(std::string_view name) {
  for (const auto& i : kPresets) {
    if (name == i.name) {
      return i.preset;
    }
  }
  return std::nullopt;
}

} // namespace qv
