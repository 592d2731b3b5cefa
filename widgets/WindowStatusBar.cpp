// SPDX-License-Identifier: BSD-3-Clause
#include "WindowStatusBar.h"

#include "ObjectMode.h"
#include "RenderView.h"
#include "SceneRenderer.h"
#include "ViewController.h"
#include "scene/SceneTime.h"
#include "series/SeriesFiles.h"

#include <vtkRenderer.h>

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>

#include <algorithm>

namespace qv {

WindowStatusBar::WindowStatusBar(QStatusBar* bar)
    : QObject(bar), bar_(bar), mode_(new QLabel(bar)), frame_(new QLabel(bar)),
      triangles_(new QLabel(bar)), time_(new QLabel(bar)), progress_(new QProgressBar(bar)) {
  progress_->setRange(0, 0);
  progress_->setMaximumWidth(160);
  progress_->hide();
  bar_->addPermanentWidget(progress_);
  bar_->addPermanentWidget(time_);
  time_->hide();
  bar_->addPermanentWidget(triangles_);
  bar_->addPermanentWidget(frame_);
  bar_->addPermanentWidget(mode_);
}

void WindowStatusBar::showMessage(const QString& text, int ms) {
  int room = bar_->width() - 16;
  for (QWidget* w : std::initializer_list<QWidget*>{progress_, time_, triangles_, frame_, mode_}) {
    if (w->isVisible()) {
      room = std::min(room, w->x() - 12);
    }
  }
  const QString shown = bar_->fontMetrics().elidedText(text, Qt::ElideRight, room);
  bar_->setToolTip(shown == text ? QString() : text);
  bar_->showMessage(shown, ms);
}

void WindowStatusBar::update(RenderView* v, const Scene& scene) {
  const auto sel = v->controller().objectMode().selected();
  const bool plane = v->controller().objectMode().sectionPlaneSelected();
  mode_->setText(plane ? tr("Object: section plane")
                 : sel && *sel < scene.size()
                     ? tr("Object: %1").arg(QString::fromStdString(scene.at(*sel).name))
                     : tr("Camera"));
  mode_->setStyleSheet(
      sel || plane ? QStringLiteral("QLabel { background: #f0b020; color: black; padding: 0 6px; }")
                   : QString());
  frame_->setText(tr("%1 ms").arg(v->renderer()->GetLastRenderTimeInSeconds() * 1000.0, 0, 'f', 1));
  triangles_->setText(tr("%L1 triangles").arg(v->controller().sceneRenderer().triangleCount()));
  // The data time, while a series is open: "t = 0.25 (step 3 of 0..49)".
  const std::vector<double> times = sceneTimes(scene);
  time_->setVisible(!times.empty() && scene.dataTime());
  if (time_->isVisible()) {
    time_->setText(tr("t = %1 (step %2 of 0..%3)")
                       .arg(*scene.dataTime(), 0, 'g', 6)
                       .arg(stepAtTime(times, *scene.dataTime()))
                       .arg(times.size() - 1));
  }
}

QString WindowStatusBar::dataTime() const {
  return time_->isVisible() ? time_->text() : QString();
}

void WindowStatusBar::setLoading(bool loading) {
  progress_->setVisible(loading);
}

QString WindowStatusBar::mode() const {
  return mode_->text();
}

QString WindowStatusBar::triangles() const {
  return triangles_->text();
}

} // namespace qv
