#pragma once
// Session commands of the window: File > Open/Save Session, Export Frames and
// Video; the Session menu; Edit > Copy/Paste View; View > Bookmarks.
#include <QObject>
#include <QString>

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
  QString sessionPath() const { return path_; }
  // Renders to PNG frames (isVideo false) or an .ogv, with a progress dialog.
  bool exportReplay(const QString& target, bool isVideo, double fps);
  void copyView();
  bool pasteView();

private:
  void error(const QString& title, const QString& message);
  void rebuildBookmarks();

  QWidget* window_;
  SceneDocument* document_;
  SessionController* session_;
  ViewArea* area_;
  QMenu* bookmarks_ = nullptr;
  QString path_;
};

} // namespace qv
