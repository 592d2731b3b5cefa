// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Session > New Orbit: how long one turn takes, about which axis, how many
// turns (the window's --orbit, --orbit-axis and --orbit-turns).
#include "session/OrbitSession.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace qv {

class OrbitDialog : public QDialog {
  Q_OBJECT
public:
  explicit OrbitDialog(QWidget* parent = nullptr);

  double seconds() const;
  OrbitAxis axis() const;
  int turns() const;

private:
  QDoubleSpinBox* seconds_;
  QComboBox* axis_;
  QSpinBox* turns_;
};

} // namespace qv
