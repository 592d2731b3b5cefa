// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// One VTK render view in the window: a QVTKOpenGLNativeWidget driving a
// ViewController (the same one batch mode uses offscreen), inside a frame that
// shows whether it is the active view.
#include <vtkSmartPointer.h>

#include <QFrame>

#include <memory>

class QTimer;
class QVTKOpenGLNativeWidget;
class vtkCallbackCommand;
class vtkGenericOpenGLRenderWindow;
class vtkObject;
class vtkOrientationMarkerWidget;
class vtkRenderer;
class vtkRenderWindow;
class vtkTextActor;

namespace qv {

class ViewController;

class RenderView : public QFrame {
  Q_OBJECT
public:
  explicit RenderView(QWidget* parent = nullptr);
  ~RenderView() override;

  ViewController& controller() const { return *controller_; }
  vtkRenderer* renderer() const;
  vtkRenderWindow* renderWindow() const;
  QVTKOpenGLNativeWidget* vtkWidget() const { return widget_; }
  void render();

  void setActiveFrame(bool active);
  bool hasKeyboardFocus() const;
  void setHelpVisible(bool visible);
  bool helpVisible() const;
  vtkTextActor* helpActor() const;
  void setOrientationMarkerVisible(bool visible);
  bool orientationMarkerVisible() const;

  // The text of the in-view shortcuts overlay (also the Help sheet).
  static QString shortcutsText();

signals:
  void cameraChanged();
  void objectChanged(int index);
  void interactionEnded();
  void pickModeChanged();
  void keyframeRequested();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void updateFrame();
  void fitHelp();
  static void onStyleEvent(vtkObject* caller, unsigned long eventId, void* clientData,
                           void* callData);

  QVTKOpenGLNativeWidget* widget_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::unique_ptr<ViewController> controller_;
  vtkSmartPointer<vtkCallbackCommand> observer_;
  vtkSmartPointer<vtkOrientationMarkerWidget> marker_;
  vtkSmartPointer<vtkTextActor> help_;
  // Polls, while a surface is split on a worker, for the split to draw.
  QTimer* splitPoll_;
  vtkSmartPointer<vtkCallbackCommand> afterRender_;
  bool active_ = false;
};

} // namespace qv
