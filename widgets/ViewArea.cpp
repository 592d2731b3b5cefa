// SPDX-License-Identifier: BSD-3-Clause
#include "ViewArea.h"

#include "RenderView.h"
#include "ViewController.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>

#include <QEvent>
#include <QGridLayout>

namespace qv {

ViewArea::ViewArea(QWidget* parent) : QWidget(parent), grid_(new QGridLayout(this)) {
  grid_->setContentsMargins(0, 0, 0, 0);
  grid_->setSpacing(2);
  rebuild();
}

ViewArea::~ViewArea() = default;

void ViewArea::setLayoutMode(Layout layout) {
  if (layout == layout_) {
    return;
  }
  layout_ = layout;
  rebuild();
}

void ViewArea::rebuild() {
  const int wanted = layout_ == Layout::Single ? 1 : (layout_ == Layout::Quad ? 4 : 2);
  // Keep existing views (and their cameras); add or drop at the end.
  while (static_cast<int>(views_.size()) > wanted) {
    RenderView* v = views_.back();
    views_.pop_back();
    grid_->removeWidget(v);
    v->deleteLater();
  }
  while (static_cast<int>(views_.size()) < wanted) {
    auto* v = new RenderView(this);
    v->vtkWidget()->installEventFilter(this);
    connect(v, &RenderView::cameraChanged, this, [this, v] { onCameraChanged(v); });
    if (!views_.empty()) {
      v->controller().style()->SetCameraState(
          views_.front()->controller().style()->GetCameraState());
    }
    views_.push_back(v);
    if (scene_) {
      v->controller().syncScene(*scene_);
      if (views_.size() > 1) {
        v->controller().style()->SetCameraState(
            views_.front()->controller().style()->GetCameraState());
      }
    }
  }
  for (std::size_t i = 0; i < views_.size(); ++i) {
    grid_->removeWidget(views_[i]);
  }
  for (std::size_t i = 0; i < views_.size(); ++i) {
    const int n = static_cast<int>(i);
    switch (layout_) {
    case Layout::Single:
      grid_->addWidget(views_[i], 0, 0);
      break;
    case Layout::SideBySide:
      grid_->addWidget(views_[i], 0, n);
      break;
    case Layout::Stacked:
      grid_->addWidget(views_[i], n, 0);
      break;
    case Layout::Quad:
      grid_->addWidget(views_[i], n / 2, n % 2);
      break;
    }
  }
  if (active_ >= wanted) {
    active_ = 0;
  }
  setActiveView(active_);
  emit viewsRecreated();
}

void ViewArea::setActiveView(int i) {
  if (i < 0 || i >= viewCount()) {
    return;
  }
  active_ = i;
  for (int k = 0; k < viewCount(); ++k) {
    views_[static_cast<std::size_t>(k)]->setActiveFrame(k == active_ && viewCount() > 1);
  }
  emit activeViewChanged(activeView());
}

void ViewArea::setLinked(bool linked) {
  linked_ = linked;
  if (linked_) {
    onCameraChanged(activeView());
  }
}

void ViewArea::onCameraChanged(RenderView* source) {
  if (!linked_ || propagating_) {
    return;
  }
  propagating_ = true; // the others' changes must not echo back
  const CameraState state = source->controller().style()->GetCameraState();
  for (RenderView* v : views_) {
    if (v != source) {
      v->controller().style()->SetCameraState(state);
    }
  }
  propagating_ = false;
}

bool ViewArea::eventFilter(QObject* watched, QEvent* event) {
  if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::FocusIn) {
    for (int k = 0; k < viewCount(); ++k) {
      if (views_[static_cast<std::size_t>(k)]->vtkWidget() == watched && k != active_) {
        setActiveView(k);
      }
    }
  }
  return QWidget::eventFilter(watched, event);
}

void ViewArea::syncScene(Scene& scene) {
  scene_ = &scene;
  for (RenderView* v : views_) {
    v->controller().syncScene(scene);
  }
  renderAll();
}

void ViewArea::updateObject(int index) {
  for (RenderView* v : views_) {
    v->controller().updateObject(static_cast<std::size_t>(index));
  }
  renderAll();
}

void ViewArea::objectMoved(int index) {
  for (RenderView* v : views_) {
    v->controller().updateObject(static_cast<std::size_t>(index));
    vtkQuatviewTrackballStyle* style = v->controller().style();
    if (style->GetState() == VTKIS_NONE && !style->IsSpinning()) {
      v->render();
    }
  }
}

void ViewArea::renderAll() {
  for (RenderView* v : views_) {
    v->render();
  }
}

} // namespace qv
