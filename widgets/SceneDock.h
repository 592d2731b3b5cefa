#pragma once
// The Scene dock: every object with its visibility, colour and name; rename
// in place, remove, pick a colour. Selecting a row makes it the current
// object for the other docks.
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
  QListWidget* list() const { return list_; }

signals:
  void currentChanged(int index); // -1: none

private:
  void rebuild();
  void refreshRow(int index);
  static void fillRow(QListWidgetItem* item, const SceneObject& o);
  void onItemChanged(QListWidgetItem* item);
  void chooseColor();
  void removeCurrent();

  SceneDocument* document_;
  QListWidget* list_;
  bool updating_ = false;
};

} // namespace qv
