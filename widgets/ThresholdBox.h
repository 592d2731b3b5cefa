// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// "Show only" in the Colour dock (issue 30, ParaView's Threshold): a
// checkable group with the array (any of the object's arrays, its values'
// range beside it) and the range of values kept. Toggling or editing sets
// the object's threshold as one undo step; what is wrong is said under it.
#include <QGroupBox>

class QComboBox;
class QLabel;
class QLineEdit;

namespace qv {

class SceneDocument;

class ThresholdBox : public QGroupBox {
  Q_OBJECT
public:
  ThresholdBox(SceneDocument* document, QWidget* parent = nullptr);
  void setObject(int index);
  void refresh(); // the controls from the object's threshold

  // For the tests: the controls a user touches.
  QComboBox* arrayBox() const { return array_; }
  QLineEdit* minEdit() const { return min_; }
  QLineEdit* maxEdit() const { return max_; }
  QString problem() const;

private:
  void apply(); // the object's threshold from the controls

  SceneDocument* document_;
  int index_ = -1;
  bool updating_ = false;
  QComboBox* array_;
  QLineEdit* min_;
  QLineEdit* max_;
  QLabel* span_;
  QLabel* problem_;
};

} // namespace qv
