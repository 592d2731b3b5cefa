// SPDX-License-Identifier: BSD-3-Clause
#include "OrbitDialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

namespace qv {

OrbitDialog::OrbitDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("New Orbit"));
  setObjectName(QStringLiteral("orbitDialog"));
  seconds_ = new QDoubleSpinBox(this);
  seconds_->setObjectName(QStringLiteral("orbitSeconds"));
  seconds_->setRange(0.1, 3600.0);
  seconds_->setDecimals(1);
  seconds_->setValue(8.0);
  seconds_->setSuffix(tr(" s"));
  axis_ = new QComboBox(this);
  axis_->setObjectName(QStringLiteral("orbitAxis"));
  axis_->addItem(tr("The view's up"), static_cast<int>(OrbitAxis::Up));
  axis_->addItem(tr("x"), static_cast<int>(OrbitAxis::X));
  axis_->addItem(tr("y"), static_cast<int>(OrbitAxis::Y));
  axis_->addItem(tr("z"), static_cast<int>(OrbitAxis::Z));
  turns_ = new QSpinBox(this);
  turns_->setObjectName(QStringLiteral("orbitTurns"));
  turns_->setRange(1, 100);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(tr("All turns take:"), seconds_);
  form->addRow(tr("About:"), axis_);
  form->addRow(tr("Turns:"), turns_);
  form->addRow(buttons);
}

double OrbitDialog::seconds() const {
  return seconds_->value();
}

OrbitAxis OrbitDialog::axis() const {
  return static_cast<OrbitAxis>(axis_->currentData().toInt());
}

int OrbitDialog::turns() const {
  return turns_->value();
}

} // namespace qv
