// SPDX-License-Identifier: BSD-3-Clause
#include "ColorDock.h"

#include "DockScroll.h"
#include "FieldHistogramView.h"
#include "SceneDocument.h"
#include "ThresholdBox.h"
#include "compute/ComputedFields.h"
#include "fields/Colormap.h"
#include "fields/FieldHistogram.h"
#include "series/SeriesRange.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleValidator>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace qv {
namespace {
constexpr int kBins = 48;

QString number(double v) {
  return QString::number(v, 'g', 6);
}

// A range field shows its number from the start (a long one is cut on the
// right, never shows only its tail) and the whole value as its tooltip.
void showNumber(QLineEdit* e, const QString& text, double exact) {
  e->setText(text);
  e->setCursorPosition(0);
  e->setToolTip(text.isEmpty() ? QString() : QString::number(exact, 'g', 17));
}
} // namespace

ColorDock::ColorDock(SceneDocument* document, QWidget* parent)
    : QDockWidget(tr("Colour"), parent), document_(document), array_(new QComboBox),
      component_(new QComboBox), colormap_(new QComboBox),
      automatic_(new QCheckBox(tr("Automatic"))), autoKind_(new QComboBox), min_(new QLineEdit),
      max_(new QLineEdit), log_(new QCheckBox(tr("Log scale"))),
      scalarBar_(new QCheckBox(tr("Colour bar"))), allSteps_(new QPushButton(tr("Over all steps"))),
      values_(new QLabel), problem_(new QLabel), histogram_(new FieldHistogramView),
      threshold_(new ThresholdBox(document)) {
  setObjectName(QStringLiteral("ColorDock"));
  array_->setObjectName(QStringLiteral("colorByBox"));
  colormap_->setObjectName(QStringLiteral("colormapBox"));
  for (const std::string& name : colormapNames()) {
    colormap_->addItem(QString::fromStdString(name));
  }
  for (QLineEdit* e : {min_, max_}) {
    auto* v = new QDoubleValidator(e);
    v->setLocale(QLocale::c()); // "1.5", whatever the desktop's locale
    e->setValidator(v);
  }
  min_->setPlaceholderText(tr("min"));
  max_->setPlaceholderText(tr("max"));
  min_->setObjectName(QStringLiteral("rangeMin"));
  max_->setObjectName(QStringLiteral("rangeMax"));
  // Wide enough for "-0.00175555" or "-1195.52" whole.
  const int numberWidth = min_->fontMetrics().horizontalAdvance(QStringLiteral("-0.00175555")) + 12;
  min_->setMinimumWidth(numberWidth);
  max_->setMinimumWidth(numberWidth);
  autoKind_->setObjectName(QStringLiteral("autoRangeBox"));
  autoKind_->addItem(tr("clip outliers"), static_cast<int>(AutoRange::Smart));
  autoKind_->addItem(tr("full range"), static_cast<int>(AutoRange::Full));
  autoKind_->addItem(tr("1-99 %"), static_cast<int>(AutoRange::Percentile));
  autoKind_->setToolTip(tr("How the automatic range is taken from the values: the 1st to 99th "
                           "percentile where a few outliers would leave the surface one colour "
                           "(the default), always the whole range, or always the percentiles. "
                           "Values beyond take the end colours."));
  values_->setWordWrap(true);
  problem_->setWordWrap(true);
  problem_->setStyleSheet(QStringLiteral("color: #d9534f"));

  auto* range = new QHBoxLayout;
  range->addWidget(automatic_);
  range->addWidget(autoKind_, 1);
  range->addWidget(allSteps_);
  allSteps_->setObjectName(QStringLiteral("rangeOverAllSteps"));
  allSteps_->setToolTip(tr("A time series: fix the range to the values of every step (ParaView's "
                           "Rescale over all timesteps), read in the background"));
  range->addStretch(0);
  auto* numbers = new QHBoxLayout;
  numbers->addWidget(min_, 1);
  numbers->addWidget(new QLabel(QStringLiteral("..")));
  numbers->addWidget(max_, 1);
  auto* checks = new QHBoxLayout;
  checks->addWidget(log_);
  checks->addWidget(scalarBar_);
  auto* form = new QFormLayout;
  form->addRow(tr("Colour by"), array_);
  form->addRow(tr("Component"), component_);
  form->addRow(tr("Colormap"), colormap_);
  form->addRow(tr("Range"), range);
  form->addRow(QString(), numbers);
  form->addRow(QString(), checks);
  auto* box = new QVBoxLayout;
  box->addLayout(form);
  box->addWidget(values_);
  box->addWidget(histogram_, 1);
  box->addWidget(problem_);
  box->addWidget(threshold_);
  auto* w = new QWidget;
  w->setLayout(box);
  setWidget(scrollable(w));

  auto edited = [this] {
    if (!updating_) {
      applyEdits();
    }
  };
  connect(array_, qOverload<int>(&QComboBox::activated), this, [this, edited] {
    // A new array has its own values: its range starts automatic.
    const QSignalBlocker block(automatic_);
    automatic_->setChecked(true);
    edited();
  });
  connect(component_, qOverload<int>(&QComboBox::activated), this, edited);
  connect(colormap_, qOverload<int>(&QComboBox::activated), this, edited);
  connect(automatic_, &QCheckBox::toggled, this, edited);
  connect(autoKind_, qOverload<int>(&QComboBox::activated), this, edited);
  connect(min_, &QLineEdit::editingFinished, this, edited);
  connect(max_, &QLineEdit::editingFinished, this, edited);
  connect(log_, &QCheckBox::toggled, this, edited);
  connect(scalarBar_, &QCheckBox::toggled, this, edited);
  connect(allSteps_, &QPushButton::clicked, this, &ColorDock::rangeOverAllSteps);
  connect(document_, &SceneDocument::objectsChanged, this, [this] { setObject(index_); });
  // Behind another tab the dock does no work: a range and a histogram of
  // millions of values on every change of the object would slow its edits.
  connect(this, &QDockWidget::visibilityChanged, this, [this](bool shown) {
    if (shown) {
      refresh();
    }
  });
  connect(document_, &SceneDocument::objectChanged, this, [this](int i) {
    if (i == index_) {
      refresh();
    }
  });
  connect(document_, &SceneDocument::geometryChanged, this, [this](int i) {
    if (i == index_) {
      refresh();
    }
  });
  // The file's arrays are known once its mesh is built (scene/MeshBuild.h).
  connect(document_, &SceneDocument::meshBuilt, this, [this](int i, bool) {
    if (i == index_) {
      refresh();
    }
  });
  refresh();
}

QString ColorDock::valuesText() const {
  return values_->text();
}

void ColorDock::setObject(int index) {
  index_ = index;
  problem_->clear();
  threshold_->setObject(index);
  refresh();
}

Coloring ColorDock::fromControls() const {
  Coloring c;
  c.array = array_->currentData().toString().toStdString();
  c.component =
      component_->currentData().isValid() ? component_->currentData().toInt() : kMagnitude;
  c.colormap = colormap_->currentText().toStdString();
  c.log = log_->isChecked();
  c.scalarBar = scalarBar_->isChecked();
  c.autoRange = static_cast<AutoRange>(autoKind_->currentData().toInt());
  if (!automatic_->isChecked()) {
    bool a = false, b = false;
    const double lo = QLocale::c().toDouble(min_->text(), &a);
    const double hi = QLocale::c().toDouble(max_->text(), &b);
    if (a && b) {
      c.range = std::array<double, 2>{lo, hi};
    }
  }
  return c;
}

void ColorDock::applyEdits() {
  if (index_ < 0 || index_ >= static_cast<int>(document_->scene().size())) {
    return;
  }
  const QString problem = document_->setColoring(static_cast<std::size_t>(index_), fromControls());
  problem_->setText(problem);
  refresh(); // on a problem: back to what the object has
}

void ColorDock::refresh() {
  if (!isVisible()) {
    return; // made up to date when it is shown
  }
  threshold_->refresh();
  const QSignalBlocker blocks[] = {QSignalBlocker(array_),    QSignalBlocker(component_),
                                   QSignalBlocker(colormap_), QSignalBlocker(automatic_),
                                   QSignalBlocker(autoKind_), QSignalBlocker(log_),
                                   QSignalBlocker(scalarBar_)};
  updating_ = true;
  const Scene& scene = document_->scene();
  const bool valid = index_ >= 0 && index_ < static_cast<int>(scene.size());
  widget()->setEnabled(valid);
  array_->clear();
  array_->addItem(tr("Solid colour"), QString());
  if (!valid) {
    values_->setText(tr("No object selected."));
    histogram_->setHistogram({}, QString());
    updating_ = false;
    return;
  }
  const SceneObject& o = scene.at(static_cast<std::size_t>(index_));
  for (const FieldArray& f : o.fields) {
    const QString name = QString::fromStdString(f.name);
    array_->addItem(QStringLiteral("%1 (%2)").arg(name, associationName(f.association)), name);
  }
  for (const std::string& n : computedFieldNames()) {
    if (findField(o.fields, n) == nullptr) {
      const QString name = QString::fromStdString(n);
      array_->addItem(tr("%1 (computed)").arg(name), name);
    }
  }
  const Coloring& c = o.coloring;
  const int at = array_->findData(QString::fromStdString(c.array));
  array_->setCurrentIndex(c.active() && at >= 0 ? at : 0);
  colormap_->setCurrentText(QString::fromStdString(c.colormap));
  log_->setChecked(c.log);
  scalarBar_->setChecked(c.scalarBar);
  automatic_->setChecked(!c.range);
  autoKind_->setCurrentIndex(std::max(0, autoKind_->findData(static_cast<int>(c.autoRange))));
  const FieldArray* f = c.active() ? o.colorField.get() : nullptr;
  component_->clear();
  component_->addItem(tr("Magnitude"), kMagnitude);
  for (int k = 0; f && f->components > 1 && k < f->components; ++k) {
    component_->addItem(f->components <= 3 ? QString(QChar('X' + k)) : QString::number(k), k);
  }
  component_->setCurrentIndex(std::max(0, component_->findData(c.component)));
  component_->setEnabled(f && f->components > 1);
  for (QWidget* w : {static_cast<QWidget*>(colormap_), static_cast<QWidget*>(automatic_),
                     static_cast<QWidget*>(log_), static_cast<QWidget*>(scalarBar_)}) {
    w->setEnabled(f != nullptr);
  }
  autoKind_->setEnabled(f != nullptr && !c.range);
  allSteps_->setVisible(o.series != nullptr);
  allSteps_->setEnabled(f != nullptr);
  if (f == nullptr) {
    showNumber(min_, QString(), 0.0);
    showNumber(max_, QString(), 0.0);
    min_->setEnabled(false);
    max_->setEnabled(false);
    values_->setText(c.active() ? tr("'%1' cannot be shown.").arg(QString::fromStdString(c.array))
                                : tr("Solid colour: choose an array to colour by."));
    histogram_->setHistogram({}, QString());
    updating_ = false;
    return;
  }
  const FieldRange r = fieldRange(*f, c.component);
  const ColorScale scale = colorScale(c, *f);
  min_->setEnabled(c.range.has_value());
  max_->setEnabled(c.range.has_value());
  showNumber(min_, scale.valid ? number(scale.min) : QString(), scale.min);
  showNumber(max_, scale.valid ? number(scale.max) : QString(), scale.max);
  QString text =
      r.valid() ? tr("Values %1 .. %2, mean %3; %4 values, one per %5")
                      .arg(number(r.min), number(r.max), number(r.mean))
                      .arg(f->tuples())
                      .arg(f->association == FieldAssociation::Point ? tr("vertex") : tr("face"))
                : tr("No finite values");
  if (r.nonFinite > 0) {
    text += tr("; %1 NaN or infinite, drawn magenta").arg(r.nonFinite);
  }
  if (scale.valid) {
    // Which range is in use, and what it leaves out.
    text += tr(". Colours over %1 .. %2 (%3)")
                .arg(number(scale.min), number(scale.max),
                     QString::fromLatin1(colorScaleKindName(scale.kind)));
    const std::size_t beyond = valuesBeyond(*f, c.component, scale);
    if (beyond > 0) {
      text += tr(": %1 values beyond it take the end colours").arg(beyond);
    }
    if (!scale.categories.empty()) {
      text += tr("; %1 categories").arg(scale.categories.size());
    }
  }
  values_->setText(text);
  histogram_->setHistogram(fieldHistogram(*f, c.component, scale, kBins),
                           QString::fromStdString(c.colormap), scale);
  updating_ = false;
}

void ColorDock::rangeOverAllSteps() {
  if (index_ < 0 || index_ >= static_cast<int>(document_->scene().size())) {
    return;
  }
  const SceneObject& o = document_->scene().at(static_cast<std::size_t>(index_));
  if (!o.series || !o.coloring.active()) {
    return;
  }
  const ObjectId id = o.id;
  const SeriesListing listing = o.series->listing;
  const Coloring c = o.coloring;
  allSteps_->setEnabled(false);
  values_->setText(
      tr("Reading %n step(s) for their range...", nullptr, static_cast<int>(listing.steps.size())));
  auto* watcher = new QFutureWatcher<std::pair<FieldRange, QString>>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, id, c] {
    const auto [r, error] = watcher->result();
    watcher->deleteLater();
    allSteps_->setEnabled(true);
    const auto i = document_->scene().indexOf(id);
    if (!i) {
      return; // the object went meanwhile
    }
    if (!error.isEmpty() || !r.valid()) {
      problem_->setText(error.isEmpty() ? tr("No step has a finite value.") : error);
      refresh();
      return;
    }
    Coloring fixed = document_->scene().at(*i).coloring;
    fixed.range = std::array<double, 2>{r.min, r.max > r.min ? r.max : r.min + 1.0};
    problem_->setText(document_->setColoring(*i, fixed)); // one undo step
    refresh();
  });
  watcher->setFuture(QtConcurrent::run([listing, c]() -> std::pair<FieldRange, QString> {
    try {
      return {rangeOverSteps(listing, c.array, c.component), QString()};
    } catch (const std::exception& e) { // MeshLoadError: names the step
      return {FieldRange{}, QString::fromStdString(e.what())};
    }
  }));
}

} // namespace qv
