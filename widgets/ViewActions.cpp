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
      {"From +X\tx", ViewPreset::PlusX},      {"From -X\tShift+X", ViewPreset::MinusX},
      {"From +Y\ty", ViewPreset::PlusY},      {"From -Y\tShift+Y", ViewPreset::MinusY},
      {"From +Z\tz", ViewPreset::PlusZ},      {"From -Z\tShift+Z", ViewPreset::MinusZ},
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

  QMenu* style = menu->addMenu(tr("&Display Style"));
  const std::pair<const char*, Representation> reps[] = {
      {"&Surface", Representation::Surface},
      {"&Wireframe", Representation::Wireframe},
      {"Surface with &Edges", Representation::SurfaceWithEdges},
      {"&Points", Representation::Points}};
  for (const auto& [name, rep] : reps) {
    const Representation r = rep;
    style->addAction(tr(name), this,
                     [this, r] { setDisplay([r](SceneObject& o) { o.representation = r; }); });
  }
  style->addSeparator();
  style->addAction(tr("&Flat Shading"), this,
                   [this] { setDisplay([](SceneObject& o) { o.flatShading = true; }); });
  style->addAction(tr("S&mooth Shading"), this,
                   [this] { setDisplay([](SceneObject& o) { o.flatShading = false; }); });
  style->addAction(tr("Show/Hide &Normals"), this,
                   [this] { setDisplay([](SceneObject& o) { o.showNormals = !o.showNormals; }); });
  style->addAction(tr("Show/Hide &Bounding Box"), this,
                   [this] { setDisplay([](SceneObject& o) { o.showBounds = !o.showBounds; }); });

  QMenu* rotation = menu->addMenu(tr("&Rotation Mode"));
  rotationModes_ = new QActionGroup(this);
  const std::pair<const char*, RotationMode> modes[] = {
      {"&Incremental Trackball", RotationMode::Incremental},
      {"&Anchored Trackball (path independent)", RotationMode::Anchored},
      {"&Turntable (up stays up)", RotationMode::Turntable}};
  for (const auto& [label, mode] : modes) {
    QAction* a = rotation->addAction(tr(label));
    a->setCheckable(true);
    a->setChecked(mode == rotationMode_);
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
                                rotationStep_, 0.01, 180.0, 2, &ok);
    if (ok) {
      setRotationStep(step);
    }
  });
  spin_ = menu->addAction(tr("&Spin After Release"));
  spin_->setCheckable(true);
  spin_->setChecked(true);
  connect(spin_, &QAction::toggled, this, [this] { applyToViews(); });
  lod_ = menu->addAction(tr("Simplify Big Meshes While &Dragging"));
  lod_->setCheckable(true);
  lod_->setChecked(true);
  lod_->setToolTip(tr("Meshes of more than 400k triangles are drawn with a 200k-triangle proxy "
                      "while the mouse drags; full resolution when it stops"));
  connect(lod_, &QAction::toggled, this, [this] { applyToViews(); });
  grid_ = menu->addAction(tr("Ground &Grid"));
  grid_->setCheckable(true);
  connect(grid_, &QAction::toggled, this, [this] { applyToViews(); });
  QMenu* background = menu->addMenu(tr("Back&ground"));
  backgrounds_ = new QActionGroup(this);
  const std::pair<const char*, const char*> kinds2[] = {{"&Gradient", "gradient"},
                                                        {"&Dark", "#202226"},
                                                        {"&Black", "#000000"},
                                                        {"&White", "#ffffff"}};
  for (const auto& [label, name] : kinds2) {
    QAction* a = background->addAction(tr(label));
    a->setCheckable(true);
    a->setData(QString::fromLatin1(name));
    backgrounds_->addAction(a);
    const QString n = QString::fromLatin1(name);
    connect(a, &QAction::triggered, this, [this, n] { setBackground(n); });
  }
  background->addAction(tr("&Colour..."), this, [this] {
    const QColor c = QColorDialog::getColor(QColor(background_), nullptr, tr("Background"));
    if (c.isValid()) {
      setBackground(c.name());
    }
  });
  axes_ = menu->addAction(tr("Orientation &Axes"));
  axes_->setCheckable(true);
  axes_->setChecked(true);
  connect(axes_, &QAction::toggled, this, [this] { applyToViews(); });
  menu->addSeparator();
}

void ViewActions::setRotationMode(RotationMode mode) {
  rotationMode_ = mode;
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
  rotationStep_ = std::clamp(degrees, 0.01, 180.0);
  applyToViews();
}

void ViewActions::applyToViews() {
  for (int i = 0; i < area_->viewCount(); ++i) {
    RenderView* v = area_->view(i);
    vtkQuatviewTrackballStyle* style = v->controller().style();
    style->SetSpinEnabled(spin_->isChecked());
    if (style->GetRotationMode() != rotationMode_) {
      style->SetRotationMode(rotationMode_); // the turntable takes the view's up as its axis now
    }
    style->SetRotationStep(rotationStep_);
    SceneRenderer& scene = v->controller().sceneRenderer();
    scene.setLodThreshold(lod_->isChecked() ? SceneRenderer::kDefaultLodThreshold : 0);
    scene.setGridVisible(grid_->isChecked());
    if (background_ == QLatin1String("gradient")) {
      scene.setBackground(kDefaultBackgroundBottom, kDefaultBackgroundTop);
    } else {
      const QColor c(background_);
      const Vec3 v(c.redF(), c.greenF(), c.blueF());
      scene.setBackground(v, v);
    }
    v->setOrientationMarkerVisible(axes_->isChecked());
  }
  area_->renderAll();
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
  background_ = (name == QLatin1String("gradient") || QColor(name).isValid())
                    ? name
                    : QStringLiteral("gradient"); // an unreadable setting
  for (QAction* a : backgrounds_->actions()) {
    a->setChecked(a->data().toString() == background_);
  }
  applyToViews();
}

void ViewActions::setDisplay(const std::function<void(SceneObject&)>& edit) {
  const int i = currentObject_();
  if (i < 0 || i >= static_cast<int>(document_->scene().size())) {
    return;
  }
  edit(document_->scene().at(static_cast<std::size_t>(i)));
  emit document_->objectChanged(i);
}

} // namespace qv
