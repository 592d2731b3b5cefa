// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The data time of the series in the scene (issue 31), as a row of the
// Session strip: a slider and a spin box over every step time, the time
// shown, and Play for data time alone (each step in turn, as soon as the one
// before it is drawn; a step still loading is waited for, never the window).
// Hidden while no series is open. Owns File > Open Time Series...
#include "core/ObjectId.h"

#include <QWidget>

#include <optional>
#include <set>
#include <vector>

class QAction;
class QLabel;
class QMenu;
class QSlider;
class QSpinBox;
class QTimer;
class QToolButton;

namespace qv {

class SceneDocument;

class DataTimeBar : public QWidget {
  Q_OBJECT
public:
  explicit DataTimeBar(SceneDocument* document, QWidget* parent = nullptr);

  // File > Open Time Series...: files picked in a dialog open as one series.
  void populateFile(QMenu* file);
  // The step (0-based, of every series' times) or data time the command
  // line asked for; "" or what is wrong.
  QString showAsked(int step, std::optional<double> time);

  QSlider* slider() const { return slider_; }
  QSpinBox* stepBox() const { return step_; }
  QToolButton* playButton() const { return play_; }
  QString timeText() const;
  bool playing() const;

signals:
  void openSeriesRequested(const QStringList& files);
  // "run_0001.vtu is file 2 of 100 numbered files: ...", for the status bar,
  // once for each single file opened that has numbered siblings.
  void message(const QString& text, int ms);

private:
  void rebuild();     // the times after objects came or went
  void syncToScene(); // the controls after the data time changed
  void goToStep(int step);
  void tick();
  void offerNumberedSeries(); // the hint above, for objects opened since

  SceneDocument* document_;
  QSlider* slider_;
  QSpinBox* step_;
  QLabel* time_;
  QToolButton* play_;
  QTimer* timer_;
  std::vector<double> times_;
  std::set<ObjectId> offered_; // objects whose numbered siblings were pointed out
  int shown_ = 0;
  bool updating_ = false;
};

} // namespace qv
