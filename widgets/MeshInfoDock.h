// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Mesh info dock: counts, bounds, area, volume and topology of the
// current object, and what loading warned about. Lines too long for the dock
// (a file's path, a warning) wrap under their value, not into the label
// column and not behind a horizontal scroll bar; the path is the tooltip.
#include <QDockWidget>

class QTextEdit;

namespace qv {

class SceneDocument;

class MeshInfoDock : public QDockWidget {
  Q_OBJECT
public:
  explicit MeshInfoDock(SceneDocument* document, QWidget* parent = nullptr);
  void showObject(int index);
  QString text() const;
  // The text's widget (for tests: its wrapping and tooltip).
  QTextEdit* textWidget() const { return text_; }
  // Where a wrapped line continues: under the values, past the labels.
  static constexpr int kLabelColumn = 12;

private:
  void setText(const QString& text);

  SceneDocument* document_;
  QTextEdit* text_;
  int index_ = -1;
};

} // namespace qv
