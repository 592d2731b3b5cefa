// SPDX-License-Identifier: BSD-3-Clause
#include "SessionDock.h"

#include "DockScroll.h"
#include "SessionController.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QScrollBar>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

namespace qv {
namespace {
constexpr int kScrubSteps = 1000;
}

SessionDock::SessionDock(SessionController* session, QWidget* parent, QWidget* extraRow)
    : QDockWidget(tr("Session"), parent), session_(session), table_(new QTableWidget(0, 3)),
      scrub_(new QSlider(Qt::Horizontal)), timeLabel_(new QLabel),
      play_(new QPushButton(tr("Play"))), record_(new QPushButton(tr("Record"))),
      cycle_(new QComboBox), closed_(new QCheckBox(tr("Closed loop"))), speed_(new QDoubleSpinBox) {
  setObjectName(QStringLiteral("SessionDock"));
  // One strip along the bottom: the key frames on the left, the timeline and
  // transport on the right, so the dock takes little of the view's height.
  auto* body = new QWidget;
  auto* layout = new QHBoxLayout(body);
  layout->setContentsMargins(4, 2, 4, 2);
  table_->setHorizontalHeaderLabels({tr("Time (s)"), tr("Interpolation"), tr("Ease")});
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->setDefaultSectionSize(22);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->setFixedHeight(92); // three rows; it scrolls beyond
  table_->setMinimumWidth(170);
  layout->addWidget(table_, 2);

  auto* controls = new QVBoxLayout;
  layout->addLayout(controls, 3);
  auto* keys = new QHBoxLayout;
  add_ = new QPushButton(tr("Add Key Frame (k)"));
  auto* remove = new QPushButton(tr("Delete"));
  keys->addWidget(add_);
  keys->addWidget(remove);
  keys->addWidget(record_);
  keys->addStretch(1);
  record_->setCheckable(true);
  controls->addLayout(keys);

  auto* timeline = new QHBoxLayout;
  scrub_->setRange(0, kScrubSteps);
  timeline->addWidget(scrub_, 1);
  timeline->addWidget(timeLabel_);
  controls->addLayout(timeline);

  auto* transport = new QHBoxLayout;
  auto* stop = new QPushButton(tr("Stop"));
  transport->addWidget(play_);
  transport->addWidget(stop);
  transport->addWidget(new QLabel(tr("Speed")));
  speed_->setRange(0.05, 20.0);
  speed_->setValue(1.0);
  speed_->setSingleStep(0.25);
  speed_->setSuffix(QStringLiteral("x"));
  transport->addWidget(speed_);
  cycle_->addItems({tr("Once"), tr("Repeat"), tr("Ping-pong")});
  transport->addWidget(cycle_);
  transport->addWidget(closed_);
  transport->addStretch(1);
  controls->addLayout(transport);
  if (extraRow != nullptr) {
    controls->addWidget(extraRow);
  }
  // A strip: it scrolls sideways in a narrow window, and is always as tall
  // as its controls (the scroll bar included), never cut off below.
  QScrollArea* scroll = scrollable(body);
  scroll->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumHeight(body->minimumSizeHint().height() +
                           scroll->horizontalScrollBar()->sizeHint().height());
  setWidget(scroll);

  connect(add_, &QPushButton::clicked, session_, [this] { session_->addKeyframeAtCursor(); });
  connect(remove, &QPushButton::clicked, this, [this] { session_->removeKeyframe(selectedRow()); });
  connect(record_, &QPushButton::toggled, session_, &SessionController::setRecording);
  connect(session_, &SessionController::recordingChanged, record_, &QPushButton::setChecked);
  connect(play_, &QPushButton::clicked, this,
          [this] { session_->playing() ? session_->pause() : session_->play(); });
  connect(stop, &QPushButton::clicked, session_, &SessionController::stop);
  connect(speed_, qOverload<double>(&QDoubleSpinBox::valueChanged), session_,
          &SessionController::setSpeed);
  connect(cycle_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
    if (!updating_) {
      session_->setCycle(static_cast<CycleMode>(i));
    }
  });
  connect(closed_, &QCheckBox::toggled, this, [this](bool on) {
    if (!updating_) {
      session_->setClosed(on);
    }
  });
  connect(scrub_, &QSlider::valueChanged, this, [this](int v) {
    if (!updating_ && session_->duration() > 0.0) {
      session_->pause();
      session_->seek(session_->duration() * v / kScrubSteps);
    }
  });
  connect(table_, &QTableWidget::cellDoubleClicked, this,
          [this](int row, int) { session_->jumpTo(row); });
  connect(table_, &QTableWidget::cellChanged, this, [this](int row, int column) {
    if (updating_ || column != 0) {
      return;
    }
    bool ok = false;
    const double t = table_->item(row, 0)->text().toDouble(&ok);
    if (ok && std::isfinite(t) && t >= 0.0) {
      session_->retime(row, t);
    } else {
      rebuild(); // not a time: show the old one again
    }
  });
  connect(session_, &SessionController::changed, this, &SessionDock::rebuild);
  connect(session_, &SessionController::timeChanged, this, &SessionDock::onTimeChanged);
  connect(session_, &SessionController::playingChanged, this,
          [this](bool playing) { play_->setText(playing ? tr("Pause") : tr("Play")); });
  rebuild();
}

int SessionDock::selectedRow() const {
  const auto rows = table_->selectionModel()->selectedRows();
  return rows.isEmpty() ? table_->rowCount() - 1 : rows.first().row();
}

QString SessionDock::timeText() const {
  return timeLabel_->text();
}

void SessionDock::rebuild() {
  {
    const QScopedValueRollback<bool> guard(updating_, true);
    const Session& s = session_->session();
    table_->setRowCount(static_cast<int>(s.keyframes.size()));
    for (int row = 0; row < table_->rowCount(); ++row) {
      const Keyframe& k = s.keyframes[static_cast<std::size_t>(row)];
      table_->setItem(row, 0, new QTableWidgetItem(QString::number(k.time, 'g', 10)));
      auto* interp = new QComboBox;
      interp->addItems({tr("Constant"), tr("Linear"), tr("Smooth")});
      interp->setCurrentIndex(static_cast<int>(k.interpolation));
      connect(interp, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, row](int i) {
        session_->setInterpolation(row, static_cast<Interpolation>(i));
      });
      table_->setCellWidget(row, 1, interp);
      auto* ease = new QComboBox;
      ease->addItems({tr("None"), tr("Ease in"), tr("Ease out"), tr("Ease in and out")});
      ease->setCurrentIndex(static_cast<int>(k.ease));
      connect(ease, qOverload<int>(&QComboBox::currentIndexChanged), this,
              [this, row](int i) { session_->setEase(row, static_cast<Ease>(i)); });
      table_->setCellWidget(row, 2, ease);
    }
    cycle_->setCurrentIndex(static_cast<int>(s.cycle));
    closed_->setChecked(s.closed);
  }
  onTimeChanged(session_->time());
}

void SessionDock::onTimeChanged(double) {
  // What the view shows, never a playback time that looped past the end.
  const double d = session_->duration();
  const double t = session_->shownTime();
  timeLabel_->setText(tr("%1 / %2 s").arg(t, 0, 'f', 2).arg(d, 0, 'f', 2));
  add_->setToolTip(tr("Adds the view as a key frame at %1 s").arg(session_->time(), 0, 'f', 2));
  const QScopedValueRollback<bool> guard(updating_, true);
  scrub_->setValue(d > 0.0 ? static_cast<int>(std::lround(t / d * kScrubSteps)) : 0);
}

} // namespace qv
