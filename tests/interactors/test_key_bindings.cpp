// The binding table (interactors/KeyBindings.h) is the one source of the
// view's keys: the style dispatches through it, the help overlay is made
// from it, and the README's key table must say the same.
#include "BatchHarness.h"
#include "KeyBindings.h"
#include "QuatviewEvents.h"
#include "math/ViewPreset.h"
#include "vtkQuatviewTrackballStyle.h"

#include <vtkCallbackCommand.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <gtest/gtest.h>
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
    const std::string row = "| " + g.gesture + " | " + g.help + " |";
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
    EXPECT_NE(text.find(g.gesture), std::string::npos) << g.gesture;
  }
}

// Each character reaches the style's action: presets turn the camera to
// their orientation, the request events fire.
TEST(KeyBindings, TheStyleDispatchesEveryBoundCharacter) {
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(200, 150);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkRenderWindowInteractor> iren;
  iren->SetRenderWindow(window);
  vtkNew<vtkQuatviewTrackballStyle> style;
  style->SetDefaultRenderer(renderer);
  iren->SetInteractorStyle(style);
  std::vector<unsigned long> fired;
  vtkNew<vtkCallbackCommand> spy;
  spy->SetClientData(&fired);
  spy->SetCallback([](vtkObject*, unsigned long id, void* data, void*) {
    static_cast<std::vector<unsigned long>*>(data)->push_back(id);
  });
  for (unsigned long e :
       {qv::PickToggleRequestEvent, qv::AddKeyframeRequestEvent, qv::HelpToggleRequestEvent}) {
    style->AddObserver(e, spy);
  }
  const std::pair<char, qv::ViewPreset> presets[] = {
      {'x', qv::ViewPreset::PlusX},    {'X', qv::ViewPreset::MinusX}, {'y', qv::ViewPreset::PlusY},
      {'Y', qv::ViewPreset::MinusY},   {'z', qv::ViewPreset::PlusZ},  {'Z', qv::ViewPreset::MinusZ},
      {'i', qv::ViewPreset::Isometric}};
  auto type = [&](char c) {
    iren->SetEventInformation(10, 10, 0, 0, c, 0, nullptr);
    iren->InvokeEvent(vtkCommand::CharEvent, nullptr);
  };
  for (const auto& [c, preset] : presets) {
    type(c);
    const qv::Quat q = style->GetCameraState().qRot;
    EXPECT_NEAR(std::abs(glm::dot(q, qv::presetOrientation(preset))), 1.0, 1e-12) << c;
  }
  const bool parallel = style->GetCameraState().parallel;
  type('o');
  EXPECT_NE(style->GetCameraState().parallel, parallel);
  fired.clear();
  for (char c : std::string("pkh?")) {
    type(c);
  }
  EXPECT_EQ(fired,
            (std::vector<unsigned long>{qv::PickToggleRequestEvent, qv::AddKeyframeRequestEvent,
                                        qv::HelpToggleRequestEvent, qv::HelpToggleRequestEvent}));
}
