// SPDX-License-Identifier: BSD-3-Clause
#include "TransformDock.h"

#include "DockScroll.h"
#include "SceneDocument.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace qv {
namespace {
constexpr int kSteps = 1000; // slider resolution over a box's range

// Slider position u in [0, 1] <-> value. Scale is logarithmic (a pixel is the
// same ratio at 0.1 as at 5, and 1 sits near the middle); shear is a signed
// square, fine near 0 where most shears of interest are, coarse at +-3.
double fromUnit(TransformDock::Curve curve, double u, double min, double max) {
  if (curve == TransformDock::Curve::Log) {
    return min * std::pow(max / min, u);
  }
  const double c = 2.0 * u - 1.0; // [-1, 1]
  return 0.5 * (min + max) + 0.5 * (max - min) * c * std::abs(c);
}

double toUnit(TransformDock::Curve curve, double v, double min, double max) {
  if (curve == TransformDock::Curve::Log) {
    return std::log(v / min) / std::log(max / min);
  }
  const double c = (v - 0.5 * (min + max)) / (0.5 * (max - min)); // c |c|
  return 0.5 * (1.0 + std::copysign(std::sqrt(std::abs(c)), c));
}
} // namespace

TransformDock::TransformDock(SceneDocument* document, QWidget* parent)
    : QDockWidget(tr("Transform"), parent), document_(document) {
  setObjectName(QStringLiteral("TransformDock"));
  auto* body = new QWidget;
  auto* layout = new QVBoxLayout(body);
  auto* grid = new QGridLayout;
  grid->setVerticalSpacing(2);
  int row = 0;
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    scale_[static_cast<std::size_t>(i)] =
        addRow(grid, row, tr("Scale %1").arg(axes[i]), 0.05, 10.0, 1.0, Curve::Log);
    row += 2;
  }
  uniform_ = addRow(grid, row, tr("Uniform"), 0.05, 10.0, 1.0, Curve::Log);
  row += 2;
  for (std::size_t i = 0; i < kAllShearPairs.size(); ++i) {
    shear_[i] =
        addRow(grid, row,
               tr("Shear %1").arg(QString::fromUtf8(shearPairName(kAllShearPairs[i]).data(), 2)),
               -3.0, 3.0, 0.0, Curve::SignedSquare);
    row += 2;
  }
  layout->addLayout(grid);
  auto* buttons = new QHBoxLayout;
  auto* applyButton = new QPushButton(tr("Apply"));
  auto* resetButton = new QPushButton(tr("Reset"));
  applyButton->setToolTip(tr("Bake the previewed shear and scale into the mesh's vertices"));
  resetButton->setToolTip(tr("Return to the geometry as loaded"));
  buttons->addWidget(applyButton);
  buttons->addWidget(resetButton);
  layout->addLayout(buttons);
  layout->addStretch(1);
  // Ten rows do not fit every window: they scroll instead of squeezing.
  setWidget(scrollable(body));
  connect(applyButton, &QPushButton::clicked, this, &TransformDock::apply);
  connect(resetButton, &QPushButton::clicked, this, &TransformDock::reset);
  connect(uniform_.box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double u) {
    if (updating_) {
      return;
    }
    updating_ = true;
    for (auto& r : scale_) {
      r.box->setValue(u);
    }
    updating_ = false;
    onValueChanged();
  });
  // A bake, its undo or a reset drops the object's preview: the dock's
  // numbers go back to the identity with it, so what it shows is drawn.
  connect(document_, &SceneDocument::geometryChanged, this, [this](int i) {
    if (i == index_) {
      clearValues();
    }
  });
  setObject(-1);
}

int TransformDock::sliderPosition(Curve curve, double value, double min, double max) {
  return static_cast<int>(
      std::lround(std::clamp(toUnit(curve, value, min, max), 0.0, 1.0) * kSteps));
}

double TransformDock::sliderValue(Curve curve, int position, double min, double max) {
  return fromUnit(curve, static_cast<double>(position) / kSteps, min, max);
}

TransformDock::Row TransformDock::addRow(QGridLayout* grid, int row, const QString& label,
                                         double min, double max, double value, Curve curve) {
  // Label and number on one line, the slider the dock's whole width below.
  Row r;
  r.slider = new QSlider(Qt::Horizontal);
  r.slider->setRange(0, kSteps);
  r.box = new QDoubleSpinBox;
  r.box->setRange(min, max);
  r.box->setDecimals(3);
  r.box->setSingleStep(0.01);
  r.box->setValue(value);
  r.slider->setValue(sliderPosition(curve, value, min, max));
  grid->addWidget(new QLabel(label), row, 0);
  grid->addWidget(r.box, row, 1);
  grid->addWidget(r.slider, row + 1, 0, 1, 2);
  QDoubleSpinBox* box = r.box;
  QSlider* slider = r.slider;
  connect(slider, &QSlider::valueChanged, box, [box, min, max, curve](int s) {
    const double v = sliderValue(curve, s, min, max);
    if (sliderPosition(curve, box->value(), min, max) != s) {
      box->setValue(v);
    }
  });
  connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this, slider, min, max, curve](double v) {
            const QSignalBlocker block(slider);
            slider->setValue(sliderPosition(curve, v, min, max));
            if (!updating_) {
              onValueChanged();
            }
          });
  return r;
}

ShearScale TransformDock::values() const {
  ShearScale v;
  v.scale = Vec3(scale_[0].box->value(), scale_[1].box->value(), scale_[2].box->value());
  for (std::size_t i = 0; i < shear_.size(); ++i) {
    v.shear[i] = shear_[i].box->value();
  }
  return v;
}

void TransformDock::setValues(const ShearScale& v) {
  updating_ = true;
  for (int i = 0; i < 3; ++i) {
    scale_[static_cast<std::size_t>(i)].box->setValue(v.scale[i]);
  }
  for (std::size_t i = 0; i < shear_.size(); ++i) {
    shear_[i].box->setValue(v.shear[i]);
  }
  updating_ = false;
  onValueChanged();
}

void TransformDock::onValueChanged() {
  const Scene& scene = document_->scene();
  if (index_ < 0 || index_ >= static_cast<int>(scene.size())) {
    return;
  }
  const auto i = static_cast<std::size_t>(index_);
  // About the centre of the mesh's own bounds: the object stays in place.
  const Vec3 centre = localBounds(scene.at(i)).center();
  document_->setPreview(i, shearScaleMatrix(values(), centre));
}

void TransformDock::clearValues() {
  updating_ = true;
  for (auto& r : scale_) {
    r.box->setValue(1.0);
  }
  uniform_.box->setValue(1.0);
  for (auto& r : shear_) {
    r.box->setValue(0.0);
  }
  updating_ = false;
}

void TransformDock::setObject(int index) {
  // A preview that was not applied belongs to the dock's values; it is
  // dropped when another object becomes current.
  if (index_ >= 0 && index_ != index && index_ < static_cast<int>(document_->scene().size())) {
    document_->setPreview(static_cast<std::size_t>(index_), Mat4(1.0));
  }
  index_ = index;
  clearValues();
  widget()->setEnabled(index >= 0);
}

void TransformDock::apply() {
  if (index_ >= 0) {
    document_->bakePreview(static_cast<std::size_t>(index_));
    clearValues();
  }
}

void TransformDock::reset() {
  if (index_ >= 0) {
    document_->resetGeometry(static_cast<std::size_t>(index_));
    clearValues();
  }
}

} // namespace qv
