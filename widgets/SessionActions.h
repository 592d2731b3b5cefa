// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Session commands of the window: File > Open/Save Session, Export Frames and
// Video; the Session menu; Edit > Copy/Paste View; View > Bookmarks.
#include "session/OrbitSession.h"
#include "session/Session.h"

#include <QObject>
#include <QString>

class QAction;
class QActionGroup;
class QMenu;
class QWidget;

namespace qv {

class SceneDocument;
class SessionController;
class ViewArea;

class SessionActions : public QObject {
  Q_OBJECT
public:
  SessionActions(QWidget* window, SceneDocument* document, SessionController* session,
                 ViewArea* area);

  void populateFile(QMenu* file);
  void populateEdit(QMenu* edit);
  void populateSession(QMenu* menu);
  void populateBookmarks(QMenu* menu);

  // Replaces the scene with the session's meshes; errors in a dialog.
  bool openSession(const QString& path);
  bool saveSession(const QString& path);
  // File > Save Session: asks where (the last session file offered); false
  // when cancelled or the write failed (and said why).
  bool saveSessionAs();
  QString sessionPath() const { return path_; }
  // Renders to PNG frames (isVideo false) or an .ogv, with a progress
  // dialog, at width x height (0: the active view's size), rounded down to
  // even sizes. Says what it wrote through message().
  bool exportReplay(const QString& target, bool isVideo, double fps, int width = 0, int height = 0);
  QAction* cycleAction(CycleMode mode) const;
  // Replaces the key frames with an orbit from the active view (bookmarks,
  // fps and the scene stay); asks first when that discards unsaved key
  // frames, unless `ask` is false. False if the user said no.
  bool newOrbit(double seconds, OrbitAxis axis, int turns, bool ask = true);
  void copyView();
  bool pasteView();

signals:
  void message(const QString& text); // for the status bar
  void pathChanged();                // a session file was opened or saved

private:
  void askAndExport(const QString& target, bool isVideo);
  void syncCycle();
  void error(const QString& title, const QString& message);
  void rebuildBookmarks();

  QWidget* window_;
  SceneDocument* document_;
  SessionController* session_;
  ViewArea* area_;
  QMenu* bookmarks_ = nullptr;
  QActionGroup* cycles_ = nullptr;
  QString path_;
};

} // namespace qv
