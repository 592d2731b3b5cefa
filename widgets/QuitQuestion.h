// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the window asks before it closes: only when something the user
// would lose has changed (key frames or bookmarks not in a session file,
// edits since the last save; opening files and moving the camera lose
// nothing), offering Save Session / Discard / Cancel (issue 27).
#include <QString>

class QWidget;

namespace qv {

class SceneDocument;
class SessionActions;
class SessionController;

class QuitQuestion {
public:
  QuitQuestion(QWidget* window, const SceneDocument& document, const SessionController& session,
               SessionActions& sessionActions);

  // "2 key frames and 1 edit of the scene", or empty when nothing is lost.
  QString unsavedWork() const;
  // True when the window may close: nothing is lost, or the user saved
  // the session or chose Discard; false on Cancel or a save that failed.
  bool mayClose() const;

private:
  QWidget* window_;
  const SceneDocument& document_;
  const SessionController& session_;
  SessionActions& sessionActions_;
};

} // namespace qv
