// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// File > Reload (F5) and File > Watch Files (--watch, as f3d's): objects
// read again from disk (scene/SceneReload.h), keeping the camera, their
// placement, colouring and the session. Watching, a change to an object's
// file (a series' listing or steps, or a numbered series' folder, where new
// steps appear) reloads that object a moment after the writing stops.
#include <QObject>
#include <QStringList>

class QAction;
class QFileSystemWatcher;
class QMenu;
class QTimer;

namespace qv {

class SceneDocument;

class FileReload : public QObject {
  Q_OBJECT
public:
  explicit FileReload(SceneDocument* document, QObject* parent = nullptr);

  void populateFile(QMenu* file);
  void reloadAll();
  void setWatching(bool on);
  bool watching() const { return watching_; }
  QStringList watchedFiles() const;

signals:
  void message(const QString& text, int ms);
  void errors(const QStringList& lines);

private:
  void rewatch();
  void changed(const QString& path);
  void reloadChanged();

  SceneDocument* document_;
  QFileSystemWatcher* watcher_;
  QTimer* settle_;
  QAction* watchAction_ = nullptr;
  QStringList changed_;
  bool watching_ = false;
};

} // namespace qv
