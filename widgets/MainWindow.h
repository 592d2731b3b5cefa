#pragma once
// The main window: menus, status bar and the render view. It wires actions to
// the document and the view; it does no loading or math of its own.
#include <QMainWindow>

class QAction;

namespace qv {

class RenderView;
class SceneDocument;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(SceneDocument* document, QWidget* parent = nullptr);

  RenderView* view() const { return view_; }
  QAction* openAction() const { return openAction_; }
  QAction* quitAction() const { return quitAction_; }

  // Opens files and shows one dialog for all that failed.
  void openFiles(const QStringList& files);

private:
  void createActions();
  void onObjectsChanged();
  void showAbout();

  SceneDocument* document_;
  RenderView* view_;
  QAction* openAction_ = nullptr;
  QAction* quitAction_ = nullptr;
};

} // namespace qv
