#include "KeyBindings.h"

#include "QuatviewEvents.h"

#include <algorithm>

namespace qv {

const std::vector<KeyBinding>& keyBindings() {
  static const std::vector<KeyBinding> table = {
      {"pP", KeyAction::PickToggle, "object", "p", "pick the object under the cursor / release it",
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
      {"kK", KeyAction::AddKeyframe, "session", "k", "add a key frame", true},
      {"c", KeyAction::ToggleSection, "inspect", "c",
       "section plane through the centre, facing you / off (p over its outline moves it)", true},
      {"C", KeyAction::FlipSection, "inspect", "C", "flip the section plane: keep the other side",
       true},
      {"mM", KeyAction::Measure, "inspect", "m",
       "measure: m over a surface point, then over a second one", true},
      {"vV", KeyAction::ToggleProbe, "inspect", "v",
       "probe on / off: hover to read the surface (face, vertex, arrays)", true},
      {"h?", KeyAction::ToggleHelp, "help", "h or ?", "show / hide this help", true},
  };
  return table;
}

const std::vector<KeySymBinding>& keySymBindings() {
  static const std::vector<KeySymBinding> table = {
      {"Left", false, KeyAction::TurnLeft, "camera", "Left / Right",
       "turn by the rotation step (15 degrees unless set), as a drag that way", true},
      {"Right", false, KeyAction::TurnRight, "camera", "", "", true},
      {"Up", false, KeyAction::TurnUp, "camera", "Up / Down",
       "turn by the rotation step, as a drag that way", true},
      {"Down", false, KeyAction::TurnDown, "camera", "", "", true},
      {"Left", true, KeyAction::RollLeft, "camera", "Shift+Left / Right",
       "roll counter-clockwise / clockwise (not in turntable mode)", true},
      {"Right", true, KeyAction::RollRight, "camera", "", "", true},
  };
  return table;
}

const std::vector<GestureBinding>& gestureBindings() {
  static const std::vector<GestureBinding> table = {
      {"Left drag", "rotate (release while moving: spin); View > Rotation Mode"},
      {"Alt+Left drag", "roll about the view axis (not in turntable mode)"},
      {"Right drag", "pan"},
      {"Shift+Left drag", "pan"},
      {"Middle drag", "zoom"},
      {"Ctrl+Left drag", "zoom"},
      {"Wheel", "zoom"},
      {"Ctrl+Wheel", "zoom towards the point under the cursor"},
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

const KeySymBinding* findKeySymBinding(const std::string& keysym, bool shift) {
  const auto& table = keySymBindings();
  const auto it = std::find_if(table.begin(), table.end(), [&](const KeySymBinding& b) {
    return b.keysym == keysym && b.shift == shift;
  });
  return it == table.end() ? nullptr : &*it;
}

std::optional<unsigned long> requestEventForAction(KeyAction action) {
  switch (action) {
  case KeyAction::PickToggle:
    return PickToggleRequestEvent;
  case KeyAction::AddKeyframe:
    return AddKeyframeRequestEvent;
  case KeyAction::ToggleHelp:
    return HelpToggleRequestEvent;
  case KeyAction::ToggleSection:
    return SectionToggleRequestEvent;
  case KeyAction::FlipSection:
    return SectionFlipRequestEvent;
  case KeyAction::Measure:
    return MeasureRequestEvent;
  case KeyAction::ToggleProbe:
    return ProbeToggleRequestEvent;
  default:
    return std::nullopt;
  }
}

std::optional<ViewPreset> presetForAction(KeyAction action) {
  switch (action) {
  case KeyAction::ViewPlusX:
    return ViewPreset::PlusX;
  case KeyAction::ViewMinusX:
    return ViewPreset::MinusX;
  case KeyAction::ViewPlusY:
    return ViewPreset::PlusY;
  case KeyAction::ViewMinusY:
    return ViewPreset::MinusY;
  case KeyAction::ViewPlusZ:
    return ViewPreset::PlusZ;
  case KeyAction::ViewMinusZ:
    return ViewPreset::MinusZ;
  case KeyAction::Isometric:
    return ViewPreset::Isometric;
  default:
    return std::nullopt;
  }
}

std::optional<TurnStep> turnForAction(KeyAction action) {
  switch (action) {
  case KeyAction::TurnLeft:
    return TurnStep{-1, 0, false, 1};
  case KeyAction::TurnRight:
    return TurnStep{1, 0, false, 1};
  case KeyAction::TurnUp:
    return TurnStep{0, 1, false, 1};
  case KeyAction::TurnDown:
    return TurnStep{0, -1, false, 1};
  case KeyAction::RollLeft:
    return TurnStep{0, 0, true, 1};
  case KeyAction::RollRight:
    return TurnStep{0, 0, true, -1};
  default:
    return std::nullopt;
  }
}

std::string shortcutsText() {
  std::size_t width = 0;
  for (const auto& g : gestureBindings()) {
    width = std::max(width, g.gesture.size());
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
    row(g.gesture, g.help);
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
