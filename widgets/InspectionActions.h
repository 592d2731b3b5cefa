// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The Inspect menu and what the views' inspection keys do in the window: the
// section plane (c, Shift+C, Pick), the probe (v) and measurements (m, the
// Measurements dock). Edits go through InspectionEdits (undoable); messages
// and probe readings go to the status bar.
#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenu;
class QMainWindow;

namespace qv {

class InspectionEdits;
class MeasurementsDock;
class RenderView;
class SceneDocument;
class ViewArea;
struct ManipulationStep;

class InspectionActions : public QObject {
  Q_OBJECT
public:
  InspectionActions(QMainWindow* window, SceneDocument* document, ViewArea* area,
                    std::function<int()> currentObject);

  InspectionEdits* edits() const { return edits_; }
  MeasurementsDock* measurementsDock() const { return dock_; }
  void populate(QMenu* menu);
  // Routes a view's c/C/m/v edits and messages through the window.
  void connectView(RenderView* view);
  // A finished drag of the picked plane: one undo step.
  void recordPlaneMove(const ManipulationStep& step);
  // Picks the plane in the active view (the Scene dock's plane row).
  void pickSectionPlane();

  QAction* sectionAction() const { return section_; }
  QAction* flipAction() const { return flip_; }
  QAction* probeAction() const { return probe_; }
  QAction* cutObjectAction() const { return cutObject_; }

signals:
  void message(const QString& text, int timeoutMs);

private:
  void refreshViews();
  void refreshMeasurements();
  void syncChecks();
  void scheduleRender();

  SceneDocument* document_;
  ViewArea* area_;
  InspectionEdits* edits_;
  MeasurementsDock* dock_;
  QAction* section_ = nullptr;
  QAction* flip_ = nullptr;
  QAction* probe_ = nullptr;
  QAction* cutObject_ = nullptr;
  bool renderPending_ = false;
  std::function<int()> currentObject_;
};

} // namespace qv
