// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The main window's status bar as a part of its own: the mode (camera or
// the picked object), the last frame's time, the triangles drawn, the data
// time while a series is open, a busy
// bar while files load, and messages shortened to the room beside them.
#include <QObject>
#include <QString>

class QLabel;
class QProgressBar;
class QStatusBar;

namespace qv {

class RenderView;
class Scene;

class WindowStatusBar : public QObject {
  Q_OBJECT
public:
  explicit WindowStatusBar(QStatusBar* bar);

  // A message for `ms` milliseconds (0: until the next). Qt draws a message
  // up to the first permanent widget and cuts it there mid-word ("material
  // (fac" running into the triangle count); it is shortened with an
  // ellipsis to the room there is instead, and whole in the tooltip.
  void showMessage(const QString& text, int ms);
  // The mode, frame time and triangle count of the active view.
  void update(RenderView* active, const Scene& scene);
  void setLoading(bool loading);

  QString mode() const;
  QString triangles() const;
  QString dataTime() const; // "" while no series is open

private:
  QStatusBar* bar_;
  QLabel* mode_;
  QLabel* frame_;
  QLabel* triangles_;
  QLabel* time_;
  QProgressBar* progress_;
};

} // namespace qv
