// SPDX-License-Identifier: BSD-3-Clause
#include "KeyBindings.h"

#include <algorithm>

namespace qv {

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> table = {
      {"pP", "pick", "object", "p", "pick the object under the cursor / release it", true},
      {"rR", "reset_camera", "camera", "r", "reset view: frame all visible objects", false},
      {"x", "view +x", "camera", "x", "view from +x", false},
      {"X", "view -x", "camera", "X", "view from -x", false},
      {"y", "view +y", "camera", "y", "view from +y", false},
      {"Y", "view -y", "camera", "Y", "view from -y", false},
      {"z", "view +z", "camera", "z", "view from +z", false},
      {"Z", "view -z", "camera", "Z", "view from -z", false},
      {"iI", "view iso", "camera", "i", "isometric view", false},
      {"oO", "toggle_projection", "camera", "o", "parallel / perspective", false},
      {"kK", "add_keyframe", "session", "k", "add a key frame", true},
      {"c", "toggle_section", "inspect", "c",
       "section plane through the centre, facing you / off (p over its outline moves it)", true},
      {"C", "flip_section", "inspect", "C", "flip the section plane: keep the other side", true},
      {"mM", "measure", "inspect", "m", "measure: m over a surface point, then over a second one",
       true},
      {"vV", "toggle_probe", "inspect", "v",
       "probe on / off: hover to read the surface (face, vertex, arrays)", true},
      {"h?", "toggle_help", "help", "h or ?", "show / hide this help", true},
  };
  return table;
}

const std::vector<KeySymBinding>& keySymBindings() {
  static const std::vector<KeySymBinding> table = {
      {"Left", false, "turn left", "camera", "Left / Right",
       "turn by the rotation step (15 degrees unless set), as a drag that way", true},
      {"Right", false, "turn right", "camera", "", "", true},
      {"Up", false, "turn up", "camera", "Up / Down",
       "turn by the rotation step, as a drag that way", true},
      {"Down", false, "turn down", "camera", "", "", true},
      {"Left", true, "roll ccw", "camera", "Shift+Left / Right",
       "roll counter-clockwise / clockwise (not in turntable mode)", true},
      {"Right", true, "roll cw", "camera", "", "", true},
      {"Escape", false, "release", "object", "Esc", "release the picked object", true},
  };
  return table;
}

const std::vector<GestureBinding>& gestureBindings() {
  using B = MouseButton;
  using M = KeyModifier;
  static const std::vector<GestureBinding> table = {
      {B::Left, M::None, Gesture::Rotate, "Left drag",
       "rotate (release while moving: spin); View > Rotation Mode"},
      {B::Left, M::Alt, Gesture::Roll, "Alt+Left drag",
       "roll about the view axis (not in turntable mode)"},
      {B::Right, M::None, Gesture::Pan, "Right drag", "pan"},
      {B::Left, M::Shift, Gesture::Pan, "Shift+Left drag", "pan"},
      {B::Middle, M::None, Gesture::Zoom, "Middle drag", "zoom"},
      {B::Left, M::Ctrl, Gesture::Zoom, "Ctrl+Left drag", "zoom"},
      {B::Wheel, M::None, Gesture::Zoom, "Wheel", "zoom"},
      {B::Wheel, M::Ctrl, Gesture::ZoomToCursor, "Ctrl+Wheel",
       "zoom towards the point under the cursor"},
      {B::DoubleClick, M::None, Gesture::Orbit, "Double click", "orbit about that point"},
  };
  return table;
}

const std::vector<HelpRow>& windowKeyRows() {
  static const std::vector<HelpRow> rows = {{"Ctrl+Z / Ctrl+Shift+Z", "undo / redo"}};
  return rows;
}

const KeyBinding* findKeyBinding(char key) {
  const auto& table = keyBindings();
  const auto it = std::find_if(table.begin(), table.end(), [key](const KeyBinding& b) {
    return b.keys.find(key) != std::string::npos;
  });
  return it == table.end() ? nullptr : &*it;
}

const KeySymBinding* findKeySymBinding(const std::string& keysym, bool shift) {
  const auto& table = keySymBindings();
  const auto it = std::find_if(table.begin(), table.end(), [&](const KeySymBinding& b) {
    return b.keysym == keysym && b.shift == shift;
  });
  return it == table.end() ? nullptr : &*it;
}

const GestureBinding* findGestureBinding(MouseButton button, bool shift, bool ctrl, bool alt) {
  const auto& table = gestureBindings();
  auto row = [&](KeyModifier m) -> const GestureBinding* {
    const auto it = std::find_if(table.begin(), table.end(), [&](const GestureBinding& g) {
      return g.button == button && g.modifier == m;
    });
    return it == table.end() ? nullptr : &*it;
  };
  const std::pair<bool, KeyModifier> held[] = {
      {shift, KeyModifier::Shift}, {ctrl, KeyModifier::Ctrl}, {alt, KeyModifier::Alt}};
  for (const auto& [on, m] : held) {
    if (const GestureBinding* g = on ? row(m) : nullptr) {
      return g;
    }
  }
  return row(KeyModifier::None);
}

std::string shortcutsText() {
  std::size_t width = 0;
  for (const auto& g : gestureBindings()) {
    width = std::max(width, g.label.size());
  }
  for (const auto& r : windowKeyRows()) {
    width = std::max(width, r.label.size());
  }
  for (const auto& k : keyBindings()) {
    width = std::max(width, k.label.size());
  }
  for (const auto& k : keySymBindings()) {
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
    row(g.label, g.help);
  }
  for (const auto& r : windowKeyRows()) {
    row(r.label, r.help);
  }
  for (const auto& k : keyBindings()) {
    row(k.label, k.help);
  }
  for (const auto& k : keySymBindings()) {
    if (!k.label.empty()) { // one row for a pair ("Left / Right")
      row(k.label, k.help);
    }
  }
  return text;
}

} // namespace qv
