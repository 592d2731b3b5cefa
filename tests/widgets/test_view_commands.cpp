// SPDX-License-Identifier: BSD-3-Clause
// Every key of the binding table names a command the window's views
// register (KeyBindings.h, CommandRegistry.h): a key bound to nothing fails
// here instead of doing nothing for a user.
#include "CommandRegistry.h"
#include "GuiTestUtil.h"
#include "KeyBindings.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "vtkQuatviewTrackballStyle.h"

using namespace qvtest;

TEST(ViewCommands, EveryViewOfTheWindowRegistersEveryBoundCommand) {
  TestWindow w;
  w.window.viewArea()->setLayoutMode(qv::ViewArea::Layout::Quad);
  std::vector<std::string> commands;
  for (const auto& b : qv::keyBindings()) {
    commands.push_back(b.command);
  }
  for (const auto& b : qv::keySymBindings()) {
    commands.push_back(b.command);
  }
  for (int i = 0; i < w.window.viewArea()->viewCount(); ++i) {
    const qv::CommandRegistry& registry =
        w.window.viewArea()->view(i)->controller().style()->GetCommands();
    for (const std::string& c : commands) {
      EXPECT_TRUE(registry.has(qv::splitCommand(c).front())) << "view " << i << ": " << c;
    }
  }
}

// k over a view runs the window's add_keyframe: one key frame in the session.
TEST(ViewCommands, KOverTheViewAddsAKeyFrameThroughItsCommand) {
  TestWindow w;
  w.document.addSample();
  const std::size_t before = w.window.session()->session().keyframes.size();
  keyInView(w, Qt::Key_K, Qt::NoModifier);
  EXPECT_EQ(w.window.session()->session().keyframes.size(), before + 1);
}
