// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Measurements dock: every distance measured with m, by name, with its
// length and ends in world coordinates. Rename in place, delete, copy as
// text (one line each, the status bar's form).
#include <QDockWidget>

class QTableWidget;

namespace qv {

class InspectionEdits;
class SceneDocument;

class MeasurementsDock : public QDockWidget {
  Q_OBJECT
public:
  MeasurementsDock(SceneDocument* document, InspectionEdits* edits, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  // The selected rows (all when none is selected) as text.
  QString selectionText() const;
  void copySelection() const;
  void deleteSelection();

private:
  void rebuild();
  void onCellChanged(int row, int column);

  SceneDocument* document_;
  InspectionEdits* edits_;
  QTableWidget* table_;
  bool updating_ = false;
};

} // namespace qv
