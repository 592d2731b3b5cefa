// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The View menu: layout, camera linking, reset and presets, projection,
// display style of the current object, feature angle and edges, spin, level
// of detail, grid, background, orientation axes. Acts on the
// active view (and the current object for display styles).
#include "math/NavigationMath.h"
#include "view/ViewOptions.h"

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QMenu;
class QActionGroup;
class QSettings;

namespace qv {

class SceneDocument;
class ViewArea;

class ViewActions : public QObject {
  Q_OBJECT
public:
  ViewActions(ViewArea* area, SceneDocument* document, std::function<int()> currentObject,
              QObject* parent);

  // Fills `menu`; the dock toggles are added by the window.
  void populate(QMenu* menu);

  QAction* resetAction() const { return reset_; }
  QAction* spinAction() const { return spin_; }
  QAction* lodAction() const { return lod_; }
  QAction* gridAction() const { return grid_; }
  QAction* linkAction() const { return link_; }
  QAction* parallelAction() const { return parallel_; }
  QAction* layoutAction(int i) const;

  // Applies the options to every view (after a layout change: to the new
  // ones), the projection too when asked.
  void applyToViews(bool projectionToo = false);
  // Ticks the checkable actions after the active view's state (projection,
  // axes, layout) changed some other way.
  void syncFromView();
  QAction* axesAction() const { return axes_; }

  // What the menu's options say, as one value (view/ViewOptions.h), applied
  // to every view; setOptions() also sets each view's projection (at start:
  // the settings, then the command line).
  const ViewOptions& options() const { return options_; }
  void setOptions(const ViewOptions& options);

  // View > Rotation Mode (every view) and the arrow keys' step in degrees.
  RotationMode rotationMode() const { return options_.rotation; }
  void setRotationMode(RotationMode mode);
  QAction* rotationModeAction(RotationMode mode) const;
  double rotationStep() const { return options_.rotationStep; }
  void setRotationStep(double degrees);

  // View > Show Edges' item for `edges` (null before populate()).
  QAction* edgeAction(EdgeDisplay edges) const;

  // Ticks Display Style after the current object (its representation,
  // shading, normals and box).
  void syncDisplayStyle();
  // A Display Style item by its text without '&' ("Wireframe", "Flat Shading").
  QAction* displayAction(const QString& text) const;

  // The view options kept between runs (QSettings' "view/" keys).
  void readSettings(const QSettings& settings);
  void writeSettings(QSettings& settings) const;

  // "gradient" (quatview's), or a colour as "#rrggbb" (backgroundName());
  // set by any name parseBackground() reads.
  QString background() const;
  void setBackground(const QString& name);

private:
  void setDisplay(const std::function<void(struct DisplayStyle&)>& edit);
  void syncBackground();

  ViewArea* area_;
  SceneDocument* document_;
  std::function<int()> currentObject_;
  QAction* reset_ = nullptr;
  QAction* spin_ = nullptr;
  QAction* lod_ = nullptr;
  QAction* grid_ = nullptr;
  QAction* link_ = nullptr;
  QAction* parallel_ = nullptr;
  QAction* axes_ = nullptr;
  QActionGroup* backgrounds_ = nullptr;
  QActionGroup* layouts_ = nullptr;
  QActionGroup* representations_ = nullptr;
  QActionGroup* shading_ = nullptr;
  QAction* flat_ = nullptr;
  QAction* smooth_ = nullptr;
  QAction* normals_ = nullptr;
  QAction* bounds_ = nullptr;
  QActionGroup* rotationModes_ = nullptr;
  QActionGroup* edges_ = nullptr;
  ViewOptions options_;
};

} // namespace qv
