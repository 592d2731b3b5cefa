// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Session dock: the timeline of key frames (time, interpolation, ease),
// transport (play, pause, stop, speed), cycle mode, recording, scrubbing.
#include <QDockWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;

namespace qv {

class SessionController;

class SessionDock : public QDockWidget {
  Q_OBJECT
public:
  // `extraRow` (the data time's bar) goes under the transport, in the strip.
  explicit SessionDock(SessionController* session, QWidget* parent = nullptr,
                       QWidget* extraRow = nullptr);
  QTableWidget* table() const { return table_; }
  QString timeText() const;
  QPushButton* recordButton() const { return record_; }

private:
  void rebuild();
  void onTimeChanged(double t);
  int selectedRow() const;

  SessionController* session_;
  QTableWidget* table_;
  QSlider* scrub_;
  QLabel* timeLabel_;
  QPushButton* play_;
  QPushButton* record_;
  QPushButton* add_ = nullptr;
  QComboBox* cycle_;
  QCheckBox* closed_;
  QDoubleSpinBox* speed_;
  bool updating_ = false;
};

} // namespace qv
