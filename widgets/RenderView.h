#pragma once
// One VTK render view in the window: a QVTKOpenGLNativeWidget driving a
// ViewController (the same one batch mode uses offscreen).
#include <QVTKOpenGLNativeWidget.h>

#include <vtkSmartPointer.h>

#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace qv {

class ViewController;

class RenderView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
public:
  explicit RenderView(QWidget* parent = nullptr);
  ~RenderView() override;

  ViewController& controller() const { return *controller_; }
  vtkRenderer* renderer() const;
  void render();

private:
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  std::unique_ptr<ViewController> controller_;
};

} // namespace qv
