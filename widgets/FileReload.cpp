// SPDX-License-Identifier: BSD-3-Clause
#include "FileReload.h"

#include "SceneDocument.h"
#include "scene/SceneReload.h"

#include <QAction>
#include <QFileSystemWatcher>
#include <QKeySequence>
#include <QMenu>
#include <QTimer>

#include <algorithm>

namespace qv {

namespace {
// A simulation writes a step in pieces: reloaded once the writing has been
// quiet this long.
constexpr int kSettleMs = 300;
} // namespace

FileReload::FileReload(SceneDocument* document, QObject* parent)
    : QObject(parent), document_(document), watcher_(new QFileSystemWatcher(this)),
      settle_(new QTimer(this)) {
  settle_->setSingleShot(true);
  settle_->setInterval(kSettleMs);
  connect(settle_, &QTimer::timeout, this, &FileReload::reloadChanged);
  connect(watcher_, &QFileSystemWatcher::fileChanged, this, &FileReload::changed);
  connect(watcher_, &QFileSystemWatcher::directoryChanged, this, &FileReload::changed);
  connect(document_, &SceneDocument::objectsChanged, this, &FileReload::rewatch);
}

void FileReload::populateFile(QMenu* file) {
  QAction* reload = file->addAction(tr("&Reload"), this, &FileReload::reloadAll);
  reload->setObjectName(QStringLiteral("actionReload"));
  reload->setShortcut(QKeySequence::Refresh);
  watchAction_ = file->addAction(tr("&Watch Files"));
  watchAction_->setObjectName(QStringLiteral("actionWatchFiles"));
  watchAction_->setCheckable(true);
  watchAction_->setChecked(watching_);
  connect(watchAction_, &QAction::toggled, this, &FileReload::setWatching);
}

void FileReload::setWatching(bool on) {
  watching_ = on;
  if (watchAction_ && watchAction_->isChecked() != on) {
    watchAction_->setChecked(on);
  }
  rewatch();
}

QStringList FileReload::watchedFiles() const {
  return watcher_->files() + watcher_->directories();
}

void FileReload::rewatch() {
  // A file replaced by a rename (an atomic write) leaves the watcher: the
  // paths are given again after every change.
  const QStringList old = watchedFiles();
  if (!old.isEmpty()) {
    watcher_->removePaths(old);
  }
  if (!watching_) {
    return;
  }
  QStringList paths;
  const Scene& scene = document_->scene();
  for (std::size_t i = 0; i < scene.size(); ++i) {
    for (const std::string& p : watchedPaths(scene.at(i))) {
      paths << QString::fromStdString(p);
    }
  }
  paths.removeDuplicates();
  if (!paths.isEmpty()) {
    watcher_->addPaths(paths);
  }
}

void FileReload::changed(const QString& path) {
  if (!changed_.contains(path)) {
    changed_ << path;
  }
  settle_->start();
}

void FileReload::reloadChanged() {
  std::vector<std::size_t> which;
  const Scene& scene = document_->scene();
  for (std::size_t i = 0; i < scene.size(); ++i) {
    for (const std::string& p : watchedPaths(scene.at(i))) {
      if (changed_.contains(QString::fromStdString(p))) {
        which.push_back(i);
        break;
      }
    }
  }
  changed_.clear();
  if (!which.empty()) {
    const QStringList problems = document_->reload(which);
    emit message(
        tr("Reloaded %n object(s) that changed on disk", nullptr, static_cast<int>(which.size())),
        5000);
    if (!problems.isEmpty()) {
      emit errors(problems);
    }
  }
  rewatch();
}

void FileReload::reloadAll() {
  std::vector<std::size_t> all(document_->scene().size());
  for (std::size_t i = 0; i < all.size(); ++i) {
    all[i] = i;
  }
  const QStringList problems = document_->reload(all);
  emit message(tr("Reloaded %n object(s)", nullptr, static_cast<int>(all.size())), 5000);
  if (!problems.isEmpty()) {
    emit errors(problems);
  }
  rewatch();
}

} // namespace qv
