// SPDX-License-Identifier: BSD-3-Clause
#include "InspectionActions.h"

#include "InspectionEdits.h"
#include "InspectionTools.h"
#include "MeasurementsDock.h"
#include "ObjectManipulator.h"
#include "ObjectMode.h"
#include "RenderView.h"
#include "SceneDocument.h"
#include "SceneRenderer.h"
#include "ViewArea.h"
#include "ViewController.h"

#include <QAction>
#include <QMainWindow>
#include <QMenu>
#include <QTimer>

namespace qv {

InspectionActions::InspectionActions(QMainWindow* window, SceneDocument* document, ViewArea* area,
                                     std::function<int()> currentObject)
    : QObject(window), document_(document), area_(area),
      edits_(new InspectionEdits(document, this)),
      dock_(new MeasurementsDock(document, edits_, window)) {
  currentObject_ = std::move(currentObject);
  connect(edits_, &InspectionEdits::sectionChanged, this, &InspectionActions::refreshViews);
  connect(edits_, &InspectionEdits::measurementsChanged, this,
          &InspectionActions::refreshMeasurements);
}

void InspectionActions::populate(QMenu* menu) {
  // The menu items run what the keys run, at the active view (the keys are
  // shown as hints, not shortcuts: single keys belong to the view under the
  // pointer, ViewKeyForwarder).
  section_ = menu->addAction(tr("&Section Plane\tc"), this, [this] {
    area_->activeView()->controller().inspection().toggleSection();
  });
  section_->setObjectName(QStringLiteral("actionSectionPlane"));
  section_->setCheckable(true);
  flip_ = menu->addAction(tr("&Flip Section Plane\tC"), this,
                          [this] { area_->activeView()->controller().inspection().flipSection(); });
  flip_->setObjectName(QStringLiteral("actionFlipSection"));
  QAction* pick =
      menu->addAction(tr("Pic&k Section Plane"), this, &InspectionActions::pickSectionPlane);
  pick->setObjectName(QStringLiteral("actionPickSection"));
  // The plane cuts every object; one can be kept whole (as a reference).
  cutObject_ = menu->addAction(tr("C&ut Current Object"), this, [this](bool on) {
    const int i = currentObject_();
    if (i >= 0) {
      edits_->setObjectClipped(static_cast<std::size_t>(i), on);
    }
  });
  cutObject_->setObjectName(QStringLiteral("actionCutObject"));
  cutObject_->setCheckable(true);
  connect(menu, &QMenu::aboutToShow, this, &InspectionActions::syncChecks);
  menu->addSeparator();
  probe_ = menu->addAction(tr("&Probe\tv"), this, [this](bool on) {
    area_->activeView()->controller().inspection().setProbe(on);
  });
  probe_->setObjectName(QStringLiteral("actionProbe"));
  probe_->setCheckable(true);
  menu->addAction(dock_->toggleViewAction());
  syncChecks();
}

void InspectionActions::connectView(RenderView* view) {
  InspectionTools::Edits e;
  e.setSection = [this](const SectionPlane& p) {
    const SectionPlane before = document_->scene().section();
    const QString what = p.enabled && !before.enabled ? tr("Show Section Plane")
                         : !p.enabled                 ? tr("Hide Section Plane")
                                                      : tr("Flip Section Plane");
    edits_->setSectionPlane(p, what);
  };
  e.addMeasurement = [this](const Measurement& m) {
    edits_->addMeasurement(m);
    dock_->show(); // the first measurement brings its list up
    dock_->raise();
  };
  e.message = [this](const std::string& text) {
    emit message(QString::fromStdString(text), 8000);
  };
  e.probed = [this](const std::optional<ProbeReading>& r) {
    emit message(r ? QString::fromStdString(probeText(*r, false)) : QString(), 0);
    syncChecks();
  };
  view->controller().inspection().setEdits(std::move(e));
}

void InspectionActions::recordPlaneMove(const ManipulationStep& step) {
  // The plane moved live; the step holds its frame before and after.
  const SectionPlane before = planeFromFrame(step.before, document_->scene().section().enabled);
  edits_->recordSectionMove(before, document_->scene().section());
}

void InspectionActions::pickSectionPlane() {
  if (!document_->scene().section().enabled) {
    return; // the dock's row of a hidden plane: its tick shows it
  }
  RenderView* v = area_->activeView();
  v->controller().objectMode().selectSectionPlane();
  v->render();
}

void InspectionActions::refreshViews() {
  const bool on = document_->scene().section().enabled;
  for (int i = 0; i < area_->viewCount(); ++i) {
    ViewController& c = area_->view(i)->controller();
    if (!on && c.objectMode().sectionPlaneSelected()) {
      c.objectMode().release(); // hidden (undo, the dock's tick, a session): no pick
    }
    c.sceneRenderer().updateSection(document_->scene());
  }
  scheduleRender();
  syncChecks();
}

void InspectionActions::refreshMeasurements() {
  for (int i = 0; i < area_->viewCount(); ++i) {
    area_->view(i)->controller().sceneRenderer().updateMeasurements(document_->scene());
  }
  scheduleRender();
}

void InspectionActions::scheduleRender() {
  // Playback and several objects changing at once ask many times per frame;
  // the views draw once, when the event loop is back.
  if (renderPending_) {
    return;
  }
  renderPending_ = true;
  QTimer::singleShot(0, this, [this] {
    renderPending_ = false;
    area_->renderAll();
  });
}

void InspectionActions::syncChecks() {
  if (section_) {
    section_->setChecked(document_->scene().section().enabled);
    flip_->setEnabled(document_->scene().section().enabled);
  }
  if (probe_) {
    probe_->setChecked(area_->activeView()->controller().inspection().probing());
  }
  if (cutObject_) {
    const int i = currentObject_ ? currentObject_() : -1;
    const bool valid = i >= 0 && i < static_cast<int>(document_->scene().size());
    cutObject_->setEnabled(valid);
    cutObject_->setChecked(!valid || document_->scene().at(static_cast<std::size_t>(i)).clipped);
  }
}

} // namespace qv
