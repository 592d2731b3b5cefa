// SPDX-License-Identifier: BSD-3-Clause
#include "RenderView.h"

#include "KeyBindings.h"
#include "ObjectMode.h"
#include "QuatviewEvents.h"
#include "SceneRenderer.h"
#include "ViewController.h"
#include "vtkQuatviewTrackballStyle.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxesActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <QEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace qv {

QString RenderView::shortcutsText() {
  return QString::fromStdString(qv::shortcutsText()); // from the binding table (KeyBindings.h)
}

RenderView::RenderView(QWidget* parent)
    : QFrame(parent), widget_(new QVTKOpenGLNativeWidget(this)),
      window_(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New()),
      observer_(vtkSmartPointer<vtkCallbackCommand>::New()), splitPoll_(new QTimer(this)),
      afterRender_(vtkSmartPointer<vtkCallbackCommand>::New()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addWidget(widget_);
  setActiveFrame(false);
  widget_->installEventFilter(this);
  widget_->setRenderWindow(window_);
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  window_->AddRenderer(renderer);
  controller_ = std::make_unique<ViewController>(renderer);
  controller_->attach(window_->GetInteractor());
  // A person's first drag should not wait for the level-of-detail proxy.
  controller_->sceneRenderer().setBackgroundProxies(true);

  // A big surface is drawn smooth first and split at the feature angle on a
  // worker (FeatureSurface.h): after a frame that left one pending, look for
  // it every 50 ms and draw it when it is done.
  splitPoll_->setInterval(50);
  connect(splitPoll_, &QTimer::timeout, this, [this] {
    if (controller_->takeReadySplits()) {
      render();
    }
    if (!controller_->sceneRenderer().splitsPending()) {
      splitPoll_->stop();
    }
  });
  afterRender_->SetClientData(this);
  afterRender_->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* view = static_cast<RenderView*>(self);
    if (!view->splitPoll_->isActive() && view->controller_->sceneRenderer().splitsPending()) {
      view->splitPoll_->start();
    }
  });
  window_->AddObserver(vtkCommand::EndEvent, afterRender_);

  observer_->SetClientData(this);
  observer_->SetCallback(&RenderView::onStyleEvent);
  for (unsigned long e :
       {CameraChangedEvent, ObjectChangedEvent, InteractionEndedEvent, PickModeChangedEvent}) {
    controller_->style()->AddObserver(e, observer_);
  }
  CommandRegistry& commands = controller_->style()->GetCommands();
  commands.add("add_keyframe", [this] { emit keyframeRequested(); });
  commands.add("toggle_help", [this] {
    setHelpVisible(!helpVisible());
    render();
  });

  // Axes in the lower-left corner, like ParaView's and f3d's.
  marker_ = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
  marker_->SetOrientationMarker(vtkSmartPointer<vtkAxesActor>::New());
  marker_->SetInteractor(window_->GetInteractor());
  marker_->SetViewport(0.0, 0.0, 0.16, 0.22);
  // Not VTK's 'i' key: that is our isometric view (no VTK default key acts).
  marker_->KeyPressActivationOff();
  marker_->SetEnabled(1);
  marker_->InteractiveOff();

  help_ = vtkSmartPointer<vtkTextActor>::New();
  help_->SetInput(shortcutsText().toUtf8().constData());
  help_->GetTextProperty()->SetFontFamilyToCourier();
  help_->GetTextProperty()->SetFontSize(14);
  help_->GetTextProperty()->SetColor(1, 1, 1);
  help_->GetTextProperty()->SetBackgroundColor(0, 0, 0);
  help_->GetTextProperty()->SetBackgroundOpacity(0.6);
  // Top left, clear of the orientation axes in the lower-left corner (their
  // renderer is a layer above this one and would hide the text).
  help_->GetTextProperty()->SetVerticalJustificationToTop();
  help_->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  help_->SetPosition(0.012, 0.985);
  help_->SetVisibility(0);
  renderer->AddActor2D(help_);
}

RenderView::~RenderView() {
  window_->RemoveObserver(afterRender_);
  controller_->style()->RemoveObserver(observer_);
  controller_->style()->GetCommands().remove("add_keyframe");
  controller_->style()->GetCommands().remove("toggle_help");
  marker_->SetEnabled(0);
}

void RenderView::onStyleEvent(vtkObject*, unsigned long eventId, void* clientData, void*) {
  auto* self = static_cast<RenderView*>(clientData);
  switch (eventId) {
  case CameraChangedEvent:
    emit self->cameraChanged();
    break;
  case ObjectChangedEvent:
    if (const auto sel = self->controller_->objectMode().selected()) {
      emit self->objectChanged(static_cast<int>(*sel));
    }
    break;
  case InteractionEndedEvent:
    emit self->interactionEnded();
    break;
  case PickModeChangedEvent:
    emit self->pickModeChanged();
    break;
  default:
    break;
  }
}

vtkRenderer* RenderView::renderer() const {
  return controller_->renderer();
}

vtkRenderWindow* RenderView::renderWindow() const {
  return window_;
}

void RenderView::render() {
  window_->Render();
}

void RenderView::setActiveFrame(bool active) {
  active_ = active;
  updateFrame();
}

void RenderView::updateFrame() {
  // Orange: the active one of several views; blue: the view has the keyboard
  // (its single keys act here). Both are shown so a user knows where K goes.
  const bool focused = widget_->hasFocus();
  const QString colour =
      focused ? QStringLiteral("#3d8ee6")
              : (active_ ? QStringLiteral("#f0b020") : QStringLiteral("transparent"));
  setStyleSheet(QStringLiteral("qv--RenderView { border: 2px solid %1; }").arg(colour));
}

bool RenderView::hasKeyboardFocus() const {
  return widget_->hasFocus();
}

bool RenderView::eventFilter(QObject* watched, QEvent* event) {
  if (watched == widget_ &&
      (event->type() == QEvent::FocusIn || event->type() == QEvent::FocusOut)) {
    updateFrame();
  }
  if (watched == widget_ && event->type() == QEvent::Resize && helpVisible()) {
    fitHelp();
  }
  return QFrame::eventFilter(watched, event);
}

void RenderView::setHelpVisible(bool visible) {
  help_->SetVisibility(visible ? 1 : 0);
  fitHelp();
}

void RenderView::fitHelp() {
  // The help runs down from the top left and must stay clear of the axes in
  // the lower-left 22%: in a small view its font shrinks (to no less than 8).
  const int* size = renderer()->GetSize();
  const QString text = shortcutsText();
  const int lines = static_cast<int>(text.count(QLatin1Char('\n'))) + 1;
  const double available = 0.74 * size[1];
  const int font = std::clamp(static_cast<int>(available / (lines * 1.2)), 8, 14);
  help_->GetTextProperty()->SetFontSize(font);
}

vtkTextActor* RenderView::helpActor() const {
  return help_;
}

bool RenderView::helpVisible() const {
  return help_->GetVisibility() != 0;
}

bool RenderView::orientationMarkerVisible() const {
  return marker_->GetEnabled() != 0;
}

void RenderView::setOrientationMarkerVisible(bool visible) {
  marker_->SetEnabled(visible ? 1 : 0);
  marker_->InteractiveOff();
}

} // namespace qv
