// SPDX-License-Identifier: BSD-3-Clause
#include "ExportDialog.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QSpinBox>

#include <algorithm>

namespace qv {
namespace {
constexpr int kMaxSide = 8192; // what an offscreen llvmpipe buffer still handles
}

int ExportDialog::evenSize(int n) {
  return std::max(2, n - (n % 2));
}

ExportDialog::ExportDialog(const QString& title, double fps, int width, int height, QWidget* parent)
    : QDialog(parent), fps_(new QDoubleSpinBox), width_(new QSpinBox), height_(new QSpinBox) {
  setWindowTitle(title);
  setObjectName(QStringLiteral("exportDialog"));
  fps_->setObjectName(QStringLiteral("fps"));
  fps_->setRange(1.0, 240.0);
  fps_->setDecimals(1);
  fps_->setValue(fps);
  for (QSpinBox* box : {width_, height_}) {
    box->setRange(16, kMaxSide);
    box->setSingleStep(2);
    box->setSuffix(tr(" px"));
    // Typed odd values are rounded down when editing ends.
    connect(box, &QSpinBox::editingFinished, box, [box] { box->setValue(evenSize(box->value())); });
  }
  width_->setObjectName(QStringLiteral("width"));
  height_->setObjectName(QStringLiteral("height"));
  width_->setValue(evenSize(width));
  height_->setValue(evenSize(height));
  auto* form = new QFormLayout(this);
  form->addRow(tr("Frames per second"), fps_);
  form->addRow(tr("Width"), width_);
  form->addRow(tr("Height"), height_);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

void ExportDialog::accept() {
  // Enter in a field confirms the dialog with what was typed: it is taken
  // and made even here too, whatever order the field's own editingFinished
  // comes in, so the numbers shown are the ones exported.
  for (QAbstractSpinBox* box :
       {static_cast<QAbstractSpinBox*>(fps_), static_cast<QAbstractSpinBox*>(width_),
        static_cast<QAbstractSpinBox*>(height_)}) {
    box->interpretText();
  }
  width_->setValue(evenSize(width_->value()));
  height_->setValue(evenSize(height_->value()));
  QDialog::accept();
}

double ExportDialog::fps() const {
  return fps_->value();
}

int ExportDialog::imageWidth() const {
  return evenSize(width_->value());
}

int ExportDialog::imageHeight() const {
  return evenSize(height_->value());
}

} // namespace qv
