// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// File > Open Recent: the last files opened (QSettings), newest first, and
// the folder the Open dialog starts in.
#include <QObject>
#include <QStringList>

#include <functional>

class QMenu;

namespace qv {

class RecentFiles : public QObject {
  Q_OBJECT
public:
  // `open` opens files chosen from the menu.
  RecentFiles(QMenu* menu, std::function<void(const QStringList&)> open, QObject* parent);

  // Files just opened: first in the list, their folder the last one.
  void add(const QStringList& files);
  // The folder of the last file opened (the Open dialog's start).
  static QString lastDirectory();

private:
  void rebuild();

  QMenu* menu_;
  std::function<void(const QStringList&)> open_;
};

} // namespace qv
