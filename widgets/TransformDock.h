// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Transform dock: per-axis and uniform scale and the six shears of the
// current object (reference 9.1), previewed live on the actor's matrix;
// Apply bakes them into the vertices, Reset returns to the loaded geometry.
#include "math/ShearScale.h"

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

  // How a slider maps onto its range (see the .cpp); public for the tests.
  enum class Curve { Log, SignedSquare };
  static int sliderPosition(Curve curve, double value, double min, double max);
  static double sliderValue(Curve curve, int position, double min, double max);
  QSlider* shearSlider(std::size_t i) const { return shear_.at(i).slider; }
  QSlider* scaleSlider(std::size_t i) const { return scale_.at(i).slider; }

private:
  struct Row {
    QSlider* slider = nullptr;
    QDoubleSpinBox* box = nullptr;
  };
  Row addRow(QGridLayout* grid, int row, const QString& label, double min, double max, double value,
             Curve curve);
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
