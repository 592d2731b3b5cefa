// SPDX-License-Identifier: BSD-3-Clause
#include "CameraCommands.h"

#include "CommandRegistry.h"
#include "math/ViewPreset.h"
#include "vtkQuatviewTrackballStyle.h"

#include <map>
#include <utility>

namespace qv {

void addCameraCommands(CommandRegistry& commands, vtkQuatviewTrackballStyle& style) {
  // The style owns the registry, so it outlives every handler.
  vtkQuatviewTrackballStyle* s = &style;
  commands.add("reset_camera", [s] { s->ResetView(); });
  commands.add("toggle_projection",
               [s] { s->SetParallelProjection(!s->GetCameraState().parallel); });
  commands.add("view", [s](const std::vector<std::string>& args) {
    const auto preset = args.size() == 1 ? presetFromName(args[0]) : std::nullopt;
    if (preset) {
      s->ApplyPreset(*preset);
    }
    return preset.has_value();
  });
  commands.add("turn", [s](const std::vector<std::string>& args) {
    static const std::map<std::string, std::pair<double, double>> directions = {
        {"left", {-1, 0}}, {"right", {1, 0}}, {"up", {0, 1}}, {"down", {0, -1}}};
    const auto it = args.size() == 1 ? directions.find(args[0]) : directions.end();
    if (it == directions.end()) {
      return false;
    }
    s->TurnByStep(it->second.first, it->second.second);
    return true;
  });
  commands.add("roll", [s](const std::vector<std::string>& args) {
    if (args.size() != 1 || (args[0] != "ccw" && args[0] != "cw")) {
      return false;
    }
    s->RollByStep(args[0] == "ccw" ? 1.0 : -1.0);
    return true;
  });
}

} // namespace qv
