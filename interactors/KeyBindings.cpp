#include "KeyBindings.h"

#include <algorithm>

namespace qv {

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> table = {
      {"pP", KeyAction::PickToggle, "object", "P", "pick the object under the cursor / release it",
       true},
      {"rR", KeyAction::ResetView, "camera", "r", "reset view: frame all visible objects", false},
      {"x", KeyAction::ViewPlusX, "camera", "x", "view from +x", false},
      {"X", KeyAction::ViewMinusX, "camera", "X", "view from -x", false},
      {"y", KeyAction::ViewPlusY, "camera", "y", "view from +y", false},
      {"Y", KeyAction::ViewMinusY, "camera", "Y", "view from -y", false},
      {"z", KeyAction::ViewPlusZ, "camera", "z", "view from +z", false},
      {"Z", KeyAction::ViewMinusZ, "camera", "Z", "view from -z", false},
      {"iI", KeyAction::Isometric, "camera", "i", "isometric view", false},
      {"oO", KeyAction::ToggleProjection, "camera", "o", "parallel / perspective", false},
      {"kK", KeyAction::AddKeyframe, "session", "K", "add a keyframe", true},
      {"h?", KeyAction::ToggleHelp, "help", "h or ?", "show / hide this help", true},
  };
  return table;
}

const std::vector<GestureBinding>& gestureBindings() {
  static const std::vector<GestureBinding> table = {
      {"Left drag", "rotate (release while moving: spin)"},
      {"Right drag", "pan"},
      {"Shift+Left drag", "pan"},
      {"Middle drag", "zoom"},
      {"Ctrl+Left drag", "zoom"},
      {"Wheel", "zoom"},
      {"Double click", "orbit about that point"},
      {"Esc", "release the picked object"},
      {"Ctrl+Z / Ctrl+Shift+Z", "undo / redo"},
  };
  return table;
}

const KeyBinding* findKeyBinding(char key) {
  const auto& table = keyBindings();
  const auto it = std::find_if(table.begin(), table.end(), [key](const KeyBinding& b) {
    return b.keys.find(key) != std::string::npos;
  });
  return it == table.end() ? nullptr : &*it;
}

std::string shortcutsText() {
  std::size_t width = 0;
  for (const auto& g : gestureBindings()) {
    width = std::max(width, g.gesture.size());
  }
  for (const auto& k : keyBindings()) {
    width = std::max(width, k.label.size());
  }
  std::string text;
  auto row = [&](const std::string& left, const std::string& right) {
    if (!text.empty()) {
      text += '\n';
    }
    text += left + std::string(width + 3 - left.size(), ' ') + right;
  };
  for (const auto& g : gestureBindings()) {
    row(g.gesture, g.help);
  }
  for (const auto& k : keyBindings()) {
    row(k.label, k.help);
  }
  return text;
}

} // namespace qv
