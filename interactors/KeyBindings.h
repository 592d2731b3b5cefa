// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Every key and mouse gesture of a view, in one table, as f3d's interactor
// keeps its bindings: the trackball style dispatches keys and buttons through
// it, and the in-view help, Help > Keyboard and Mouse and the README's tables
// are made from it or checked against it (tests/interactors).
#include <string>
#include <vector>

namespace qv {

// A key names a command of the view's CommandRegistry (CommandRegistry.h)
// with its words: "view +x", "turn left". Whoever carries a command out
// registers it; the table is the only place a key is bound.
struct KeyBinding {
  std::string keys;    // the characters that trigger it ("rR", "?h")
  std::string command; // "reset_camera", "view +x", ...
  std::string group;   // "camera", "object", "session", "help"
  std::string label;   // how the help writes the keys ("x y z / X Y Z" is one row)
  std::string help;
  bool inObjectMode; // also while an object is picked (the camera is frozen)
};

// Keys without a character (arrows, Esc), by VTK's key symbol.
struct KeySymBinding {
  std::string keysym; // "Left", "Right", "Up", "Down", "Escape"
  bool shift;
  std::string command;
  std::string group;
  std::string label;
  std::string help;
  bool inObjectMode;
};

// The mouse: a button with at most one modifier makes one gesture. The style
// starts the gesture the table gives, so the help, the README and the
// behaviour (tests/interactors/test_gestures.cpp) come from these rows.
enum class MouseButton { Left, Middle, Right, Wheel, DoubleClick };
enum class KeyModifier { None, Shift, Ctrl, Alt };
enum class Gesture {
  Rotate,       // the trackball (or the turntable), release while moving spins
  Roll,         // about the view axis
  Pan,          // in the view plane
  Zoom,         // towards L
  ZoomToCursor, // the point under the cursor stays there
  Orbit,        // move L to the picked point
};

struct GestureBinding {
  MouseButton button;
  KeyModifier modifier;
  Gesture gesture;
  std::string label; // "Shift+Left drag"
  std::string help;
};

// Help rows for the window's own keys that act over a view (undo, redo).
struct HelpRow {
  std::string label;
  std::string help;
};

const std::vector<KeyBinding>& keyBindings();
const std::vector<KeySymBinding>& keySymBindings();
const std::vector<GestureBinding>& gestureBindings();
const std::vector<HelpRow>& windowKeyRows();

// The binding a typed character triggers, or nullptr (then the key does
// nothing: none of VTK's default keys is inherited).
const KeyBinding* findKeyBinding(char key);
const KeySymBinding* findKeySymBinding(const std::string& keysym, bool shift);
// The gesture of a button with the modifiers held: a held modifier's row
// first (Shift, then Ctrl, then Alt), else the button's plain row.
const GestureBinding* findGestureBinding(MouseButton button, bool shift, bool ctrl, bool alt);

// The in-view help overlay and the Help sheet: gestures, then keys.
std::string shortcutsText();

} // namespace qv
