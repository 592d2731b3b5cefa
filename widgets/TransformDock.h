#pragma once
// The Transform dock: per-axis and uniform scale and the six shears of the
// current object (reference 9.1), previewed live on the actor's matrix;
// Apply bakes them into the vertices, Reset returns to the loaded geometry.
#include "ShearScale.h"

#include <QDockWidget>

#include <array>

class QCheckBox;
class QGridLayout;
class QDoubleSpinBox;
class QSlider;

namespace qv {

class SceneDocument;

class TransformDock : public QDockWidget {
  Q_OBJECT
public:
  explicit TransformDock(SceneDocument* document, QWidget* parent = nullptr);
  void setObject(int index);
  ShearScale values() const;
  void setValues(const ShearScale& v); // updates the preview
  void apply();
  void reset();

private:
  struct Row {
    QSlider* slider = nullptr;
    QDoubleSpinBox* box = nullptr;
  };
  Row addRow(QGridLayout* grid, int row, const QString& label, double min, double max,
             double value);
  void onValueChanged();
  void clearValues();

  SceneDocument* document_;
  int index_ = -1;
  std::array<Row, 3> scale_;
  Row uniform_;
  std::array<Row, 6> shear_;
  bool updating_ = false;
};

} // namespace qv
