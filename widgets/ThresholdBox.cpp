// SPDX-License-Identifier: BSD-3-Clause
#include "ThresholdBox.h"

#include "SceneDocument.h"
#include "fields/FieldStats.h"
#include "fields/Threshold.h"

#include <QComboBox>
#include <QDoubleValidator>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <cmath>

namespace qv {
namespace {

// The finite values' range of a field's numbers (a vector's magnitude).
std::pair<double, double> span(const FieldArray& f) {
  const FieldRange r = fieldRange(f);
  return r.valid() ? std::pair{r.min, r.max} : std::pair{double(INFINITY), -double(INFINITY)};
}

} // namespace

ThresholdBox::ThresholdBox(SceneDocument* document, QWidget* parent)
    : QGroupBox(tr("Show only"), parent), document_(document), array_(new QComboBox),
      min_(new QLineEdit), max_(new QLineEdit), span_(new QLabel), problem_(new QLabel) {
  setObjectName(QStringLiteral("thresholdBox"));
  setCheckable(true);
  setChecked(false);
  setToolTip(tr("Draw only the cells whose value is in the range (a point array: all of a "
                "cell's points), as ParaView's Threshold; a volume shows the outer surface of "
                "the cells kept, so one material of a mesh appears as its own solid."));
  array_->setObjectName(QStringLiteral("thresholdArray"));
  for (QLineEdit* e : {min_, max_}) {
    auto* v = new QDoubleValidator(e);
    v->setLocale(QLocale::c());
    e->setValidator(v);
  }
  min_->setObjectName(QStringLiteral("thresholdMin"));
  max_->setObjectName(QStringLiteral("thresholdMax"));
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color: #d9534f"));
  auto* numbers = new QHBoxLayout;
  numbers->addWidget(min_, 1);
  numbers->addWidget(new QLabel(QStringLiteral("..")));
  numbers->addWidget(max_, 1);
  auto* form = new QFormLayout;
  form->addRow(tr("Array"), array_);
  form->addRow(tr("Values"), numbers);
  form->addRow(QString(), span_);
  auto* box = new QVBoxLayout(this);
  box->addLayout(form);
  box->addWidget(problem_);

  auto edited = [this] {
    if (!updating_) {
      apply();
    }
  };
  connect(this, &QGroupBox::toggled, this, edited);
  connect(array_, qOverload<int>(&QComboBox::activated), this, [this, edited] {
    // Another array: its whole range to start from.
    const QString name = array_->currentData().toString();
    for (const FieldArray& f : document_->scene().at(static_cast<std::size_t>(index_)).fields) {
      if (QString::fromStdString(f.name) == name) {
        const auto [lo, hi] = span(f);
        min_->setText(QString::number(lo, 'g', 10));
        max_->setText(QString::number(hi, 'g', 10));
      }
    }
    edited();
  });
  connect(min_, &QLineEdit::editingFinished, this, edited);
  connect(max_, &QLineEdit::editingFinished, this, edited);
}

QString ThresholdBox::problem() const {
  return problem_->text();
}

void ThresholdBox::setObject(int index) {
  index_ = index;
  problem_->clear();
  refresh();
}

void ThresholdBox::refresh() {
  const QSignalBlocker a(this), b(array_);
  updating_ = true;
  const Scene& scene = document_->scene();
  const bool valid = index_ >= 0 && index_ < static_cast<int>(scene.size());
  setEnabled(valid);
  array_->clear();
  if (!valid) {
    updating_ = false;
    return;
  }
  const SceneObject& o = scene.at(static_cast<std::size_t>(index_));
  for (const FieldArray& f : o.fields) {
    array_->addItem(QString::fromStdString(f.name) +
                        (f.association == FieldAssociation::Cell ? tr(" (cells)") : QString()),
                    QString::fromStdString(f.name));
  }
  setChecked(o.threshold.active());
  if (o.threshold.active()) {
    array_->setCurrentIndex(array_->findData(QString::fromStdString(o.threshold.array)));
    min_->setText(QString::number(o.threshold.min, 'g', 10));
    max_->setText(QString::number(o.threshold.max, 'g', 10));
  }
  const FieldArray* f = findField(o.fields, array_->currentData().toString().toStdString());
  if (f != nullptr) {
    const auto [lo, hi] = span(*f);
    span_->setText(tr("its values: %1 .. %2").arg(lo, 0, 'g', 6).arg(hi, 0, 'g', 6));
    if (!o.threshold.active() && min_->text().isEmpty()) {
      min_->setText(QString::number(lo, 'g', 10));
      max_->setText(QString::number(hi, 'g', 10));
    }
  } else {
    span_->setText(o.fields.empty() ? tr("(the object has no arrays)") : QString());
  }
  updating_ = false;
}

void ThresholdBox::apply() {
  if (index_ < 0 || index_ >= static_cast<int>(document_->scene().size())) {
    return;
  }
  Threshold t;
  if (isChecked()) {
    bool a = false, b = false;
    t.array = array_->currentData().toString().toStdString();
    t.min = QLocale::c().toDouble(min_->text(), &a);
    t.max = QLocale::c().toDouble(max_->text(), &b);
    if (!a || !b || t.array.empty()) {
      problem_->setText(tr("Show only wants an array and two numbers"));
      return;
    }
  }
  problem_->setText(document_->setThreshold(static_cast<std::size_t>(index_), t));
  refresh(); // on a problem: back to what the object has
}

} // namespace qv
