// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Scene dock: every object with its visibility, colour and name; rename
// in place, remove, pick a colour. Selecting a row makes it the current
// object for the other docks. Once a section plane was shown it has a row
// of its own at the end: its check shows and hides it, selecting it picks it
// in the active view.
#include <QDockWidget>

class QListWidget;
class QListWidgetItem;

namespace qv {

class SceneDocument;
struct SceneObject;

class SceneDock : public QDockWidget {
  Q_OBJECT
public:
  explicit SceneDock(SceneDocument* document, QWidget* parent = nullptr);

  int currentIndex() const;
  void setCurrentIndex(int index);
  // The section plane's row becomes current (the plane was picked in a view):
  // the docks show no object, and nothing is picked again.
  void setSectionCurrent();
  QListWidget* list() const { return list_; }
  // The section plane's row, or -1.
  int sectionRow() const;
  void rebuild();
  // The plane's row only (added, ticked, removed): the current object and
  // the other docks stay as they are.
  void refreshSectionRow();

signals:
  void currentChanged(int index); // -1: none (or the plane's row)
  void sectionToggled(bool on);
  void sectionChosen();

private:
  void refreshRow(int index);
  static void fillRow(QListWidgetItem* item, const SceneObject& o);
  QListWidgetItem* makeSectionItem() const;
  void onItemChanged(QListWidgetItem* item);
  void chooseColor();
  void removeCurrent();

  SceneDocument* document_;
  QListWidget* list_;
  bool updating_ = false;
  int objectRows_ = 0; // rows of objects at the last rebuild (the plane's row follows)
};

} // namespace qv
