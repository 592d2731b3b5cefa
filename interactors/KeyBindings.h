#pragma once
// Every key and mouse gesture of a view, in one table, as f3d's interactor
// keeps its bindings: the trackball style dispatches keys through it, and the
// in-view help, Help > Keyboard and Mouse and the README's tables are made
// from it or checked against it (tests/interactors).
#include "math/ViewPreset.h"

#include <optional>
#include <string>
#include <vector>

namespace qv {

enum class KeyAction {
  PickToggle,
  ResetView,
  ViewPlusX,
  ViewMinusX,
  ViewPlusY,
  ViewMinusY,
  ViewPlusZ,
  ViewMinusZ,
  Isometric,
  ToggleProjection,
  AddKeyframe,
  ToggleHelp,
  TurnLeft, // arrow keys: turn by the rotation step as a drag that way would
  TurnRight,
  TurnUp,
  TurnDown,
  RollLeft, // Shift+arrows: roll the scene counter-clockwise / clockwise
  RollRight,
  ToggleSection, // the section plane, its flip, measurements and the probe
  FlipSection,
  Measure,
  ToggleProbe,
};

struct KeyBinding {
  std::string keys; // the characters that trigger it ("rR", "?h")
  KeyAction action;
  std::string group; // "camera", "object", "session", "help"
  std::string label; // how the help writes the keys ("x y z / X Y Z" is one row)
  std::string help;
  bool inObjectMode; // also while an object is picked (the camera is frozen)
};

// Keys without a character (arrows), by VTK's key symbol.
struct KeySymBinding {
  std::string keysym; // "Left", "Right", "Up", "Down"
  bool shift;
  KeyAction action;
  std::string group;
  std::string label;
  std::string help;
  bool inObjectMode;
};

// What the mouse does; the style implements these in its button handlers.
struct GestureBinding {
  std::string gesture;
  std::string help;
};

const std::vector<KeyBinding>& keyBindings();
const std::vector<KeySymBinding>& keySymBindings();
const std::vector<GestureBinding>& gestureBindings();

// The binding a typed character triggers, or nullptr (then the key does
// nothing: none of VTK's default keys is inherited).
const KeyBinding* findKeyBinding(char key);
const KeySymBinding* findKeySymBinding(const std::string& keysym, bool shift);

// The app-level event (QuatviewEvents.h) an action asks for, when it is one
// the style does not carry out itself (P, K, h, c, C, m, v).
std::optional<unsigned long> requestEventForAction(KeyAction action);

// The preset view an action shows (x, X, ..., i), if it is one.
std::optional<ViewPreset> presetForAction(KeyAction action);

// The turn an arrow key makes: a screen direction (dx, dy) turned by the
// rotation step, or a roll (sign +1 counter-clockwise).
struct TurnStep {
  double dx = 0, dy = 0;
  bool roll = false;
  double sign = 1;
};
std::optional<TurnStep> turnForAction(KeyAction action);

// The in-view help overlay and the Help sheet: gestures, then keys.
std::string shortcutsText();

} // namespace qv
