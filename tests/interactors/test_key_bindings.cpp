// SPDX-License-Identifier: BSD-3-Clause
// The binding table (interactors/KeyBindings.h) is the one source of the
// view's keys: the style dispatches through it, the help overlay is made
// from it, and the README's key table must say the same.
#include "BatchHarness.h"
#include "CommandRegistry.h"
#include "KeyBindings.h"
#include "ViewController.h"
#include "math/ViewPreset.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>
#include <memory>
#include <regex>
#include <set>
#include <sstream>

namespace {

// The single characters named in backticks in the README's key table (the
// table whose header is "| key | |").
std::set<char> readmeKeys() {
  std::istringstream in(qvtest::readText(std::string(QUATVIEW_SOURCE_DIR) + "/README.md"));
  std::set<char> keys;
  bool inTable = false;
  const std::regex tick("`([^`]+)`");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| key |", 0) == 0) {
      inTable = true;
      continue;
    }
    if (inTable && line.rfind("|", 0) != 0) {
      break;
    }
    if (!inTable) {
      continue;
    }
    // Only the first column names keys.
    const std::string first = line.substr(0, line.find('|', 1));
    for (std::sregex_iterator it(first.begin(), first.end(), tick), end; it != end; ++it) {
      const std::string k = (*it)[1];
      if (k.size() == 1) {
        keys.insert(k[0]);
      }
    }
  }
  return keys;
}

} // namespace

TEST(KeyBindings, NoCharacterIsBoundTwice) {
  std::set<char> seen;
  for (const auto& b : qv::keyBindings()) {
    for (char c : b.keys) {
      EXPECT_TRUE(seen.insert(c).second) << "'" << c << "' is bound twice";
      EXPECT_EQ(qv::findKeyBinding(c), &b);
    }
  }
  // VTK's defaults stay unbound; c is ours (the section plane), not VTK's
  // camera/actor switch.
  for (char c : std::string("eqw3sfujta")) {
    EXPECT_EQ(qv::findKeyBinding(c), nullptr) << c;
  }
}

TEST(KeyBindings, TheReadmeKeyTableMatchesTheBindingTable) {
  const std::set<char> readme = readmeKeys();
  ASSERT_FALSE(readme.empty()) << "no key table in README.md";
  std::set<char> bound;
  for (const auto& b : qv::keyBindings()) {
    // The README names each key once, in lower case where both cases act alike.
    const bool bothCases = b.keys.size() == 2 && std::tolower(b.keys[0]) == std::tolower(b.keys[1]);
    bound.insert(bothCases ? static_cast<char>(std::tolower(b.keys[0])) : b.keys[0]);
    if (!bothCases) {
      for (char c : b.keys) {
        bound.insert(c);
      }
    }
  }
  for (char c : bound) {
    EXPECT_TRUE(readme.count(c)) << "README's key table lacks '" << c << "'";
  }
  for (char c : readme) {
    EXPECT_TRUE(bound.count(c)) << "README names '" << c << "', which no binding has";
  }
}

TEST(KeyBindings, TheReadmeListsEveryGestureAndArrowKeyAsTheTableDoes) {
  const std::string readme = qvtest::readText(std::string(QUATVIEW_SOURCE_DIR) + "/README.md");
  for (const auto& g : qv::gestureBindings()) {
    const std::string row = "| " + g.label + " | " + g.help + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "README lacks the row " << row;
  }
  for (const auto& r : qv::windowKeyRows()) {
    const std::string row = "| " + r.label + " | " + r.help + " |";
    EXPECT_NE(readme.find(row), std::string::npos) << "README lacks the row " << row;
  }
  for (const auto& k : qv::keySymBindings()) {
    if (!k.label.empty()) {
      const std::string row = "| " + k.label + " | " + k.help + " |";
      EXPECT_NE(readme.find(row), std::string::npos) << "README lacks the row " << row;
    }
  }
}

TEST(KeyBindings, TheHelpShowsEveryBindingAndGesture) {
  const std::string text = qv::shortcutsText();
  for (const auto& b : qv::keyBindings()) {
    EXPECT_NE(text.find(b.help), std::string::npos) << b.help;
  }
  for (const auto& b : qv::keySymBindings()) {
    EXPECT_NE(text.find(b.label), std::string::npos) << b.keysym;
    EXPECT_EQ(qv::findKeySymBinding(b.keysym, b.shift), &b);
  }
  for (const auto& g : qv::gestureBindings()) {
    EXPECT_NE(text.find(g.label), std::string::npos) << g.label;
    EXPECT_EQ(qv::findGestureBinding(g.button, g.modifier == qv::KeyModifier::Shift,
                                     g.modifier == qv::KeyModifier::Ctrl,
                                     g.modifier == qv::KeyModifier::Alt),
              &g)
        << g.label;
  }
  for (const auto& r : qv::windowKeyRows()) {
    EXPECT_NE(text.find(r.label), std::string::npos) << r.label;
  }
}

namespace {

// An offscreen view with the style attached, as ViewController makes one.
struct StyledView {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindowInteractor> iren;
  std::unique_ptr<qv::ViewController> controller;
  StyledView() {
    window->SetOffScreenRendering(1);
    window->SetSize(200, 150);
    window->AddRenderer(renderer);
    iren->SetRenderWindow(window);
    controller = std::make_unique<qv::ViewController>(renderer);
    controller->attach(iren);
  }
  vtkQuatviewTrackballStyle* style() const { return controller->style(); }
  void type(char c) {
    iren->SetEventInformation(10, 10, 0, 0, c, 0, nullptr);
    iren->InvokeEvent(vtkCommand::CharEvent, nullptr);
  }
};

// The commands only a window or a batch run can carry out (RenderView and
// BatchRunner register them; tests/widgets checks the window's).
const std::set<std::string> kAppCommands = {"add_keyframe", "toggle_help"};

} // namespace

// Adding a key is one binding and one command: a binding whose command no
// one registers would be a key that does nothing.
TEST(KeyBindings, EveryBindingNamesACommandTheViewRegistersWithWordsItAccepts) {
  StyledView v;
  std::vector<std::string> commands;
  for (const auto& b : qv::keyBindings()) {
    commands.push_back(b.command);
  }
  for (const auto& b : qv::keySymBindings()) {
    commands.push_back(b.command);
  }
  qv::CommandRegistry& registry = v.style()->GetCommands();
  for (const std::string& command : commands) {
    const std::string name = qv::splitCommand(command).front();
    if (kAppCommands.count(name)) {
      EXPECT_FALSE(registry.has(name)) << name << " is the window's, not the view's";
      continue;
    }
    ASSERT_TRUE(registry.has(name)) << "no command '" << name << "' for the binding " << command;
    EXPECT_TRUE(registry.run(command)) << command << " refused its words";
  }
  EXPECT_FALSE(registry.run("view sideways"));
  EXPECT_FALSE(registry.run("turn"));
  EXPECT_FALSE(registry.run("reset_camera now"));
  EXPECT_FALSE(registry.run("no_such_command"));
  // A controller's commands leave with it; the style's own stay.
  vtkSmartPointer<vtkQuatviewTrackballStyle> style = v.style();
  v.controller.reset();
  EXPECT_FALSE(style->GetCommands().has("pick"));
  EXPECT_TRUE(style->GetCommands().has("reset_camera"));
}

TEST(CommandRegistry, SplitsWordsRunsByNameAndReplaces) {
  EXPECT_EQ(qv::splitCommand("  view   +x "), (std::vector<std::string>{"view", "+x"}));
  EXPECT_TRUE(qv::splitCommand("").empty());
  qv::CommandRegistry r;
  std::vector<std::string> got;
  r.add("say", [&got](const std::vector<std::string>& args) {
    got = args;
    return !args.empty();
  });
  EXPECT_TRUE(r.run("say a b"));
  EXPECT_EQ(got, (std::vector<std::string>{"a", "b"}));
  EXPECT_FALSE(r.run("say"));
  EXPECT_FALSE(r.run(""));
  int n = 0;
  r.add("say", [&n] { ++n; }); // replaces
  EXPECT_TRUE(r.run("say"));
  EXPECT_FALSE(r.run("say loudly"));
  EXPECT_EQ(n, 1);
  EXPECT_EQ(r.names(), (std::vector<std::string>{"say"}));
  r.remove("say");
  EXPECT_FALSE(r.has("say"));
}

// Each character reaches its command: presets turn the camera to their
// orientation, o switches the projection, p, k and h run the commands their
// owners registered.
TEST(KeyBindings, TheStyleDispatchesEveryBoundCharacter) {
  StyledView v;
  std::vector<std::string> ran;
  for (const char* name : {"pick", "add_keyframe", "toggle_help"}) {
    v.style()->GetCommands().add(name, [&ran, name] { ran.push_back(name); });
  }
  const std::pair<char, qv::ViewPreset> presets[] = {
      {'x', qv::ViewPreset::PlusX},    {'X', qv::ViewPreset::MinusX}, {'y', qv::ViewPreset::PlusY},
      {'Y', qv::ViewPreset::MinusY},   {'z', qv::ViewPreset::PlusZ},  {'Z', qv::ViewPreset::MinusZ},
      {'i', qv::ViewPreset::Isometric}};
  for (const auto& [c, preset] : presets) {
    v.type(c);
    const qv::Quat q = v.style()->GetCameraState().qRot;
    EXPECT_NEAR(std::abs(glm::dot(q, qv::presetOrientation(preset))), 1.0, 1e-12) << c;
  }
  const bool parallel = v.style()->GetCameraState().parallel;
  v.type('o');
  EXPECT_NE(v.style()->GetCameraState().parallel, parallel);
  for (char c : std::string("pkh?")) {
    v.type(c);
  }
  EXPECT_EQ(ran, (std::vector<std::string>{"pick", "add_keyframe", "toggle_help", "toggle_help"}));
}
