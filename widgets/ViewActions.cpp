// SPDX-License-Identifier: BSD-3-Clause
#include "ViewActions.h"

#include "RenderView.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "ViewArea.h"
#include "ViewController.h"
#include "math/ViewPreset.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QAction>
#include <QActionGroup>
#include <QColor>
#include <QColorDialog>
#include <QInputDialog>
#include <QMenu>
#include <QSettings>
#include <QSignalBlocker>

#include <algorithm>

namespace qv {

ViewActions::ViewActions(ViewArea* area, SceneDocument* document,
                         std::function<int()> currentObject, QObject* parent)
    : QObject(parent), area_(area), document_(document), currentObject_(std::move(currentObject)) {}

QAction* ViewActions::layoutAction(int i) const {
  return layouts_->actions().value(i);
}

void ViewActions::populate(QMenu* menu) {
  QMenu* layout = menu->addMenu(tr("&Layout"));
  layouts_ = new QActionGroup(this);
  const std::pair<const char*, ViewArea::Layout> kinds[] = {
      {"&1 View", ViewArea::Layout::Single},
      {"&2 Side by Side", ViewArea::Layout::SideBySide},
      {"2 S&tacked", ViewArea::Layout::Stacked},
      {"&4 Views", ViewArea::Layout::Quad}};
  for (const auto& [name, kind] : kinds) {
    QAction* a = layout->addAction(tr(name));
    a->setCheckable(true);
    a->setChecked(kind == area_->layoutMode());
    layouts_->addAction(a);
    const ViewArea::Layout k = kind;
    connect(a, &QAction::triggered, this, [this, k] {
      area_->setLayoutMode(k);
      applyToViews();
    });
  }
  link_ = menu->addAction(tr("Lin&k Cameras"));
  link_->setCheckable(true);
  link_->setChecked(area_->linked());
  connect(link_, &QAction::toggled, area_, &ViewArea::setLinked);
  menu->addSeparator();

  reset_ = menu->addAction(tr("&Reset View\tr"), this,
                           [this] { area_->activeView()->controller().resetView(); });
  QMenu* presets = menu->addMenu(tr("&Presets"));
  const std::pair<const char*, ViewPreset> views[] = {
      {"From +X\tx", ViewPreset::PlusX},      {"From -X\tX", ViewPreset::MinusX},
      {"From +Y\ty", ViewPreset::PlusY},      {"From -Y\tY", ViewPreset::MinusY},
      {"From +Z\tz", ViewPreset::PlusZ},      {"From -Z\tZ", ViewPreset::MinusZ},
      {"Isometric\ti", ViewPreset::Isometric}};
  for (const auto& [name, preset] : views) {
    const ViewPreset p = preset;
    presets->addAction(tr(name), this,
                       [this, p] { area_->activeView()->controller().style()->ApplyPreset(p); });
  }
  parallel_ = menu->addAction(tr("&Parallel Projection\to"));
  parallel_->setCheckable(true);
  connect(parallel_, &QAction::toggled, this, [this](bool on) {
    area_->activeView()->controller().style()->SetParallelProjection(on);
  });
  menu->addSeparator();

  // Checkable, so the menu shows the current object's style (one
  // representation of four, flat or smooth, normals and box on or off).
  QMenu* style = menu->addMenu(tr("&Display Style"));
  representations_ = new QActionGroup(this);
  const std::pair<const char*, Representation> reps[] = {
      {"&Surface", Representation::Surface},
      {"&Wireframe", Representation::Wireframe},
      {"Surface with &Edges", Representation::SurfaceWithEdges},
      {"&Points", Representation::Points}};
  for (const auto& [name, rep] : reps) {
    const Representation r = rep;
    QAction* a = style->addAction(
        tr(name), this, [this, r] { setDisplay([r](DisplayStyle& s) { s.representation = r; }); });
    a->setCheckable(true);
    a->setData(static_cast<int>(r));
    representations_->addAction(a);
  }
  style->addSeparator();
  shading_ = new QActionGroup(this);
  flat_ = style->addAction(tr("&Flat Shading"), this,
                           [this] { setDisplay([](DisplayStyle& s) { s.flatShading = true; }); });
  smooth_ = style->addAction(tr("S&mooth Shading"), this, [this] {
    setDisplay([](DisplayStyle& s) { s.flatShading = false; });
  });
  for (QAction* a : {flat_, smooth_}) {
    a->setCheckable(true);
    shading_->addAction(a);
  }
  style->addSeparator();
  normals_ = style->addAction(tr("Show &Normals"), this, [this](bool on) {
    setDisplay([on](DisplayStyle& s) { s.showNormals = on; });
  });
  bounds_ = style->addAction(tr("Show &Bounding Box"), this, [this](bool on) {
    setDisplay([on](DisplayStyle& s) { s.showBounds = on; });
  });
  normals_->setCheckable(true);
  bounds_->setCheckable(true);
  connect(style, &QMenu::aboutToShow, this, &ViewActions::syncDisplayStyle);
  syncDisplayStyle();

  // Every view, every surface: where normals split, which edges are lines.
  menu->addAction(tr("Feature &Angle..."), this, [this] {
    bool ok = false;
    const double angle =
        QInputDialog::getDouble(nullptr, tr("Feature Angle"),
                                tr("Faces meeting sharper than this many degrees are shaded apart\n"
                                   "(creases stay sharp; 180: smooth everywhere):"),
                                options_.featureAngle, 0.0, 180.0, 1, &ok);
    if (ok) {
      options_.featureAngle = angle;
      applyToViews();
    }
  });
  menu->addAction(tr("Point Si&ze..."), this, [this] {
    bool ok = false;
    const double size = QInputDialog::getDouble(nullptr, tr("Point Size"),
                                                tr("Pixels across a point of a point cloud:"),
                                                options_.pointSize, 1.0, 64.0, 1, &ok);
    if (ok) {
      options_.pointSize = size;
      applyToViews();
    }
  });
  QMenu* edges = menu->addMenu(tr("Show &Edges"));
  edges_ = new QActionGroup(this);
  const std::pair<const char*, EdgeDisplay> edgeKinds[] = {{"&None", EdgeDisplay::None},
                                                           {"&Feature Edges", EdgeDisplay::Feature},
                                                           {"&All Edges", EdgeDisplay::All}};
  for (const auto& [label, kind] : edgeKinds) {
    const EdgeDisplay k = kind;
    QAction* a = edges->addAction(tr(label), this, [this, k] {
      options_.edges = k;
      applyToViews();
    });
    a->setCheckable(true);
    a->setChecked(k == options_.edges);
    a->setData(static_cast<int>(k));
    edges_->addAction(a);
  }

  QMenu* rotation = menu->addMenu(tr("&Rotation Mode"));
  rotationModes_ = new QActionGroup(this);
  const std::pair<const char*, RotationMode> modes[] = {
      {"&Incremental Trackball", RotationMode::Incremental},
      {"&Anchored Trackball (path independent)", RotationMode::Anchored},
      {"&Turntable (up stays up)", RotationMode::Turntable}};
  for (const auto& [label, mode] : modes) {
    QAction* a = rotation->addAction(tr(label));
    a->setCheckable(true);
    a->setChecked(mode == options_.rotation);
    a->setData(static_cast<int>(mode));
    a->setObjectName(QStringLiteral("actionRotation") +
                     QString::fromStdString(rotationModeName(mode)));
    rotationModes_->addAction(a);
    const RotationMode m = mode;
    connect(a, &QAction::triggered, this, [this, m] { setRotationMode(m); });
  }
  rotation->addSeparator();
  rotation->addAction(tr("Arrow Key &Step..."), this, [this] {
    bool ok = false;
    const double step =
        QInputDialog::getDouble(nullptr, tr("Arrow Key Step"), tr("Degrees per arrow key press:"),
                                options_.rotationStep, 0.01, 180.0, 2, &ok);
    if (ok) {
      setRotationStep(step);
    }
  });
  spin_ = menu->addAction(tr("&Spin After Release"));
  spin_->setCheckable(true);
  spin_->setChecked(options_.spin);
  connect(spin_, &QAction::toggled, this, [this](bool on) {
    options_.spin = on;
    applyToViews();
  });
  lod_ = menu->addAction(tr("Simplify Big Meshes While &Dragging"));
  lod_->setCheckable(true);
  lod_->setChecked(options_.levelOfDetail);
  lod_->setToolTip(tr("Meshes of more than 400k triangles are drawn with a 200k-triangle proxy "
                      "while the mouse drags; full resolution when it stops"));
  connect(lod_, &QAction::toggled, this, [this](bool on) {
    options_.levelOfDetail = on;
    applyToViews();
  });
  grid_ = menu->addAction(tr("Ground &Grid"));
  grid_->setCheckable(true);
  grid_->setChecked(options_.grid);
  connect(grid_, &QAction::toggled, this, [this](bool on) {
    options_.grid = on;
    applyToViews();
  });
  QMenu* background = menu->addMenu(tr("Back&ground"));
  backgrounds_ = new QActionGroup(this);
  // The names parseBackground() knows (--background takes them too).
  const std::pair<const char*, const char*> kinds2[] = {
      {"&Gradient", "gradient"}, {"&Dark", "dark"}, {"&Black", "black"}, {"&White", "white"}};
  for (const auto& [label, name] : kinds2) {
    QAction* a = background->addAction(tr(label));
    a->setCheckable(true);
    a->setData(QString::fromStdString(backgroundName(*parseBackground(name))));
    backgrounds_->addAction(a);
    const QString n = QString::fromLatin1(name);
    connect(a, &QAction::triggered, this, [this, n] { setBackground(n); });
  }
  background->addAction(tr("&Colour..."), this, [this] {
    const QColor c = QColorDialog::getColor(QColor(this->background()), nullptr, tr("Background"));
    if (c.isValid()) {
      setBackground(c.name());
    }
  });
  axes_ = menu->addAction(tr("Orientation &Axes"));
  axes_->setCheckable(true);
  axes_->setChecked(options_.axes);
  connect(axes_, &QAction::toggled, this, [this](bool on) {
    options_.axes = on;
    applyToViews();
  });
  menu->addSeparator();
}

void ViewActions::setRotationMode(RotationMode mode) {
  options_.rotation = mode;
  if (QAction* a = rotationModeAction(mode)) {
    a->setChecked(true);
  }
  applyToViews();
}

QAction* ViewActions::rotationModeAction(RotationMode mode) const {
  if (!rotationModes_) {
    return nullptr;
  }
  for (QAction* a : rotationModes_->actions()) {
    if (a->data().toInt() == static_cast<int>(mode)) {
      return a;
    }
  }
  return nullptr;
}

void ViewActions::setRotationStep(double degrees) {
  options_.rotationStep = std::clamp(degrees, 0.01, 180.0);
  applyToViews();
}

void ViewActions::applyToViews(bool projectionToo) {
  for (int i = 0; i < area_->viewCount(); ++i) {
    RenderView* v = area_->view(i);
    v->controller().applyViewOptions(options_, projectionToo);
    v->setOrientationMarkerVisible(options_.axes);
  }
  area_->renderAll();
}

void ViewActions::setOptions(const ViewOptions& options) {
  options_ = options;
  // The menu shows them; its signals would apply them one by one.
  for (auto [action, on] : {std::pair{spin_, options.spin},
                            {lod_, options.levelOfDetail},
                            {grid_, options.grid},
                            {axes_, options.axes}}) {
    if (action) {
      const QSignalBlocker block(action);
      action->setChecked(on);
    }
  }
  if (QAction* a = rotationModeAction(options.rotation)) {
    a->setChecked(true);
  }
  if (QAction* a = edgeAction(options.edges)) {
    a->setChecked(true);
  }
  syncBackground();
  applyToViews(true); // and the projection
}

QAction* ViewActions::edgeAction(EdgeDisplay edges) const {
  for (QAction* a : edges_ ? edges_->actions() : QList<QAction*>{}) {
    if (a->data().toInt() == static_cast<int>(edges)) {
      return a;
    }
  }
  return nullptr;
}

QString ViewActions::background() const {
  return QString::fromStdString(backgroundName(options_.background));
}

void ViewActions::syncBackground() {
  if (!backgrounds_) {
    return;
  }
  for (QAction* a : backgrounds_->actions()) {
    a->setChecked(a->data().toString() == background());
  }
}

void ViewActions::syncFromView() {
  // Checkable actions show the state, however it was changed (a key in the
  // view, a session, another view becoming active).
  RenderView* v = area_->activeView();
  const QSignalBlocker block(parallel_);
  parallel_->setChecked(v->controller().style()->GetCameraState().parallel);
  const QSignalBlocker blockAxes(axes_);
  axes_->setChecked(v->orientationMarkerVisible());
  for (int i = 0; i < 4; ++i) {
    layouts_->actions().value(i)->setChecked(static_cast<int>(area_->layoutMode()) == i);
  }
}

void ViewActions::setBackground(const QString& name) {
  // An unreadable setting: quatview's gradient.
  options_.background = parseBackground(name.toStdString()).value_or(Background{});
  syncBackground();
  applyToViews();
}

void ViewActions::setDisplay(const std::function<void(DisplayStyle&)>& edit) {
  const int i = currentObject_();
  if (i < 0 || i >= static_cast<int>(document_->scene().size())) {
    syncDisplayStyle(); // nothing to style: the checks stay as they were
    return;
  }
  DisplayStyle style = document_->scene().at(static_cast<std::size_t>(i)).display;
  edit(style);
  document_->setDisplay(static_cast<std::size_t>(i), style);
  syncDisplayStyle();
}

void ViewActions::syncDisplayStyle() {
  if (!representations_) {
    return;
  }
  const int i = currentObject_();
  const bool valid = i >= 0 && i < static_cast<int>(document_->scene().size());
  for (QActionGroup* g : {representations_, shading_}) {
    g->setEnabled(valid);
  }
  normals_->setEnabled(valid);
  bounds_->setEnabled(valid);
  if (!valid) {
    return;
  }
  const SceneObject& o = document_->scene().at(static_cast<std::size_t>(i));
  for (QAction* a : representations_->actions()) {
    a->setChecked(a->data().toInt() == static_cast<int>(o.display.representation));
  }
  (o.display.flatShading ? flat_ : smooth_)->setChecked(true);
  normals_->setChecked(o.display.showNormals);
  bounds_->setChecked(o.display.showBounds);
}

QAction* ViewActions::displayAction(const QString& text) const {
  for (QAction* a : {flat_, smooth_, normals_, bounds_}) {
    if (a && a->text().remove(QLatin1Char('&')) == text) {
      return a;
    }
  }
  for (QAction* a : representations_ ? representations_->actions() : QList<QAction*>{}) {
    if (a->text().remove(QLatin1Char('&')) == text) {
      return a;
    }
  }
  return nullptr;
}

void ViewActions::readSettings(const QSettings& settings) {
  ViewOptions o;
  o.spin = settings.value(QStringLiteral("view/spin"), true).toBool();
  o.levelOfDetail = settings.value(QStringLiteral("view/levelOfDetail"), true).toBool();
  o.grid = settings.value(QStringLiteral("view/grid"), false).toBool();
  o.background =
      parseBackground(settings.value(QStringLiteral("view/background")).toString().toStdString())
          .value_or(Background{}); // unset or unreadable: the gradient
  o.rotation = rotationModeFromName(
                   settings.value(QStringLiteral("view/rotationMode")).toString().toStdString())
                   .value_or(RotationMode::Incremental);
  o.rotationStep =
      std::clamp(settings.value(QStringLiteral("view/rotationStep"), 15.0).toDouble(), 0.01, 180.0);
  o.featureAngle = std::clamp(
      settings.value(QStringLiteral("view/featureAngle"), kDefaultFeatureAngle).toDouble(), 0.0,
      kSmoothFeatureAngle);
  o.edges = parseEdgeDisplay(settings.value(QStringLiteral("view/edges")).toString().toStdString())
                .value_or(EdgeDisplay::None);
  o.pointSize = std::clamp(
      settings.value(QStringLiteral("view/pointSize"), kDefaultPointSize).toDouble(), 1.0, 64.0);
  o.axes = options_.axes; // not kept between runs
  linkAction()->setChecked(settings.value(QStringLiteral("view/linked"), true).toBool());
  setOptions(o);
}

void ViewActions::writeSettings(QSettings& settings) const {
  settings.setValue(QStringLiteral("view/spin"), options_.spin);
  settings.setValue(QStringLiteral("view/levelOfDetail"), options_.levelOfDetail);
  settings.setValue(QStringLiteral("view/grid"), options_.grid);
  settings.setValue(QStringLiteral("view/background"), background());
  settings.setValue(QStringLiteral("view/linked"), linkAction()->isChecked());
  settings.setValue(QStringLiteral("view/rotationMode"),
                    QString::fromStdString(rotationModeName(options_.rotation)));
  settings.setValue(QStringLiteral("view/rotationStep"), options_.rotationStep);
  settings.setValue(QStringLiteral("view/featureAngle"), options_.featureAngle);
  settings.setValue(QStringLiteral("view/pointSize"), options_.pointSize);
  settings.setValue(QStringLiteral("view/edges"), QString(edgeDisplayName(options_.edges)));
}

} // namespace qv
