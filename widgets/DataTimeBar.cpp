// SPDX-License-Identifier: BSD-3-Clause
#include "DataTimeBar.h"

#include "SceneDocument.h"
#include "scene/SceneTime.h"
#include "series/SeriesFiles.h"

#include <QAction>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QScopedValueRollback>
#include <QSlider>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <filesystem>

namespace qv {

namespace {
// Play shows at most this many steps a second (ParaView's "Snap to
// TimeSteps" plays each step once, as fast as they come).
constexpr int kPlayIntervalMs = 100;

bool anyPending(const Scene& scene) {
  for (std::size_t i = 0; i < scene.size(); ++i) {
    if (scene.at(i).series && scene.at(i).series->pending) {
      return true;
    }
  }
  return false;
}
} // namespace

DataTimeBar::DataTimeBar(SceneDocument* document, QWidget* parent)
    : QWidget(parent), document_(document), slider_(new QSlider(Qt::Horizontal)),
      step_(new QSpinBox), time_(new QLabel), play_(new QToolButton), timer_(new QTimer(this)) {
  setObjectName(QStringLiteral("DataTimeBar"));
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(new QLabel(tr("Data time")));
  play_->setText(tr("Play Time"));
  play_->setCheckable(true);
  play_->setToolTip(tr("Plays the series' steps in turn (the camera stays)"));
  layout->addWidget(play_);
  slider_->setObjectName(QStringLiteral("dataTimeSlider"));
  layout->addWidget(slider_, 1);
  step_->setObjectName(QStringLiteral("dataTimeStep"));
  step_->setPrefix(tr("step "));
  layout->addWidget(step_);
  time_->setMinimumWidth(90);
  layout->addWidget(time_);
  timer_->setInterval(kPlayIntervalMs);

  connect(slider_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_) {
      goToStep(v);
    }
  });
  connect(step_, qOverload<int>(&QSpinBox::valueChanged), this, [this](int v) {
    if (!updating_) {
      goToStep(v);
    }
  });
  connect(play_, &QToolButton::toggled, this,
          [this](bool on) { on ? timer_->start() : timer_->stop(); });
  connect(timer_, &QTimer::timeout, this, &DataTimeBar::tick);
  connect(document_, &SceneDocument::objectsChanged, this, &DataTimeBar::rebuild);
  connect(document_, &SceneDocument::dataTimeChanged, this, &DataTimeBar::syncToScene);
  // A step that arrived (its object's geometry changed) may be the one Play waits for.
  connect(document_, &SceneDocument::geometryChanged, this, &DataTimeBar::syncToScene);
  rebuild();
}

void DataTimeBar::populateFile(QMenu* file) {
  QAction* open = file->addAction(tr("Open &Time Series..."), this, [this] {
    const QStringList files = QFileDialog::getOpenFileNames(
        window(), tr("Open Time Series"), QString(),
        tr("Meshes (one file opens its numbered series, several are the steps) (*)"));
    if (!files.isEmpty()) {
      emit openSeriesRequested(files);
    }
  });
  open->setObjectName(QStringLiteral("actionOpenTimeSeries"));
}

void DataTimeBar::offerNumberedSeries() {
  const Scene& scene = document_->scene();
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const SceneObject& o = scene.at(i);
    if (o.series || o.file.empty() || !offered_.insert(o.id).second) {
      continue;
    }
    if (const auto place = numberedPlace(o.file)) {
      emit message(
          tr("%1 is file %2 of %3 numbered files: File > Open Time Series... "
             "opens them as one")
              .arg(QString::fromStdString(std::filesystem::path(o.file).filename().string()))
              .arg(place->index + 1)
              .arg(place->count),
          15000);
    }
  }
}

void DataTimeBar::rebuild() {
  offerNumberedSeries();
  times_ = sceneTimes(document_->scene());
  setVisible(!times_.empty());
  if (times_.empty()) {
    play_->setChecked(false);
    return;
  }
  {
    const QScopedValueRollback<bool> guard(updating_, true);
    const int last = static_cast<int>(times_.size()) - 1;
    slider_->setRange(0, last);
    step_->setRange(0, last);
    step_->setSuffix(tr(" of 0..%1").arg(last));
  }
  if (!document_->scene().dataTime()) {
    document_->setDataTime(times_.front()); // a series just opened: its first time
  }
  syncToScene();
}

void DataTimeBar::syncToScene() {
  const std::optional<double> t = document_->scene().dataTime();
  if (times_.empty() || !t) {
    return;
  }
  shown_ = static_cast<int>(stepAtTime(times_, *t));
  const QScopedValueRollback<bool> guard(updating_, true);
  slider_->setValue(shown_);
  step_->setValue(shown_);
  time_->setText(tr("t = %1").arg(*t, 0, 'g', 6) +
                 (anyPending(document_->scene()) ? tr(" (loading)") : QString()));
}

void DataTimeBar::goToStep(int step) {
  if (step < 0 || step >= static_cast<int>(times_.size())) {
    return;
  }
  const int direction = step >= shown_ ? 1 : -1;
  document_->setDataTime(times_[static_cast<std::size_t>(step)], direction);
}

void DataTimeBar::tick() {
  if (times_.size() < 2 || anyPending(document_->scene())) {
    return; // the step asked for is still loading: wait for it, never skip
  }
  goToStep((shown_ + 1) % static_cast<int>(times_.size()));
}

QString DataTimeBar::showAsked(int step, std::optional<double> time) {
  if (times_.empty()) {
    return step >= 0 || time ? tr("--time-step and --data-time need a time series") : QString();
  }
  if (step >= static_cast<int>(times_.size())) {
    return tr("--time-step %1: the series have %2 steps (0..%3)")
        .arg(step)
        .arg(times_.size())
        .arg(times_.size() - 1);
  }
  if (step >= 0) {
    goToStep(step);
  } else if (time) {
    document_->setDataTime(*time);
  }
  return {};
}

QString DataTimeBar::timeText() const {
  return time_->text();
}

bool DataTimeBar::playing() const {
  return play_->isChecked();
}

} // namespace qv
