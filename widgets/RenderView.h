#pragma once
// One VTK render view: a QVTKOpenGLNativeWidget with its renderer and the
// actors of the scene.
#include <QVTKOpenGLNativeWidget.h>

#include <vtkSmartPointer.h>

#include <memory>

class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace qv {

class Scene;
class SceneRenderer;

class RenderView : public QVTKOpenGLNativeWidget {
  Q_OBJECT
public:
  explicit RenderView(QWidget* parent = nullptr);
  ~RenderView() override;

  vtkRenderer* renderer() const;
  SceneRenderer& sceneRenderer() const { return *sceneRenderer_; }

  void syncScene(const Scene& scene);
  void resetCamera();
  void render();

private:
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkSmartPointer<vtkRenderer> renderer_;
  std::unique_ptr<SceneRenderer> sceneRenderer_;
};

} // namespace qv
