// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Colour dock: how the current object is coloured. An array chooser
// (the file's point and cell arrays, then the computed fields) with the
// values' live range, the component of a vector, the colormap, an automatic
// or fixed range, a log scale, the colour bar, and a histogram of the values
// over the scale. Every change is one undo step (SceneDocument::setColoring).
#include "fields/Coloring.h"

#include <QDockWidget>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace qv {

class FieldHistogramView;
class SceneDocument;
class ThresholdBox;

class ColorDock : public QDockWidget {
  Q_OBJECT
public:
  explicit ColorDock(SceneDocument* document, QWidget* parent = nullptr);
  void setObject(int index);

  // For the tests: the controls a user touches.
  QComboBox* arrayBox() const { return array_; }
  QComboBox* colormapBox() const { return colormap_; }
  QCheckBox* automaticBox() const { return automatic_; }
  QComboBox* autoRangeBox() const { return autoKind_; }
  QLineEdit* minEdit() const { return min_; }
  QLineEdit* maxEdit() const { return max_; }
  QCheckBox* scalarBarBox() const { return scalarBar_; }
  QPushButton* allStepsButton() const { return allSteps_; }
  FieldHistogramView* histogram() const { return histogram_; }
  ThresholdBox* threshold() const { return threshold_; }
  QString valuesText() const;

private:
  void refresh();    // the controls from the object's colouring
  void applyEdits(); // the colouring from the controls
  Coloring fromControls() const;
  // A series: the range over all its steps, on a worker; fixed when it comes.
  void rangeOverAllSteps();

  SceneDocument* document_;
  int index_ = -1;
  bool updating_ = false;
  QComboBox* array_;
  QComboBox* component_;
  QComboBox* colormap_;
  QCheckBox* automatic_;
  QComboBox* autoKind_;
  QLineEdit* min_;
  QLineEdit* max_;
  QCheckBox* log_;
  QCheckBox* scalarBar_;
  QPushButton* allSteps_;
  QLabel* values_;
  QLabel* problem_;
  FieldHistogramView* histogram_;
  ThresholdBox* threshold_;
};

} // namespace qv
