// SPDX-License-Identifier: BSD-3-Clause
#include "RecentFiles.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace qv {
namespace {
constexpr int kMaxRecent = 10;
}

RecentFiles::RecentFiles(QMenu* menu, std::function<void(const QStringList&)> open, QObject* parent)
    : QObject(parent), menu_(menu), open_(std::move(open)) {
  rebuild();
}

QString RecentFiles::lastDirectory() {
  return QSettings().value(QStringLiteral("lastDirectory")).toString();
}

void RecentFiles::add(const QStringList& files) {
  if (files.isEmpty()) {
    return;
  }
  QSettings settings;
  settings.setValue(QStringLiteral("lastDirectory"), QFileInfo(files.last()).absolutePath());
  QStringList recent = settings.value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& f : files) {
    const QString abs = QFileInfo(f).absoluteFilePath();
    recent.removeAll(abs);
    recent.prepend(abs);
  }
  while (recent.size() > kMaxRecent) {
    recent.removeLast();
  }
  settings.setValue(QStringLiteral("recentFiles"), recent);
  rebuild();
}

void RecentFiles::rebuild() {
  menu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentFiles")).toStringList();
  for (const QString& f : recent) {
    menu_->addAction(QFileInfo(f).fileName(), this, [this, f] { open_({f}); })->setToolTip(f);
  }
  menu_->setEnabled(!recent.isEmpty());
}

} // namespace qv
