#pragma once
// The Mesh info dock: counts, bounds, area, volume and topology of the
// current object, and what loading warned about.
#include <QDockWidget>

class QLabel;
class QPlainTextEdit;

namespace qv {

class SceneDocument;

class MeshInfoDock : public QDockWidget {
  Q_OBJECT
public:
  explicit MeshInfoDock(SceneDocument* document, QWidget* parent = nullptr);
  void showObject(int index);
  QString text() const;

private:
  SceneDocument* document_;
  QPlainTextEdit* text_;
  int index_ = -1;
};

} // namespace qv
