// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The main window: menus, docks, status bar and the view area. It wires
// actions to the document, the docks and the views; loading, math and
// rendering live in those classes, not here.
#include <QMainWindow>
#include <QStringList>

class QAction;
class QMenu;

namespace qv {

class InspectionActions;
class ColorDock;
class MeshInfoDock;
class RenderView;
class SceneDock;
class SceneDocument;
class ParaViewActions;
class SessionActions;
class SessionController;
class SessionDock;
class DataTimeBar;
class FileReload;
class TransformDock;
class ViewActions;
class ViewArea;
class ObjectActions;
class RecentFiles;
class ViewKeyForwarder;
class WindowStatusBar;
struct MeshLoadResult;

class MainWindow : public QMainWindow {
  Q_OBJECT
public:
  explicit MainWindow(SceneDocument* document, QWidget* parent = nullptr);
  ~MainWindow() override;

  ViewArea* viewArea() const { return area_; }
  RenderView* activeView() const;
  SceneDock* sceneDock() const { return sceneDock_; }
  MeshInfoDock* meshInfoDock() const { return infoDock_; }
  TransformDock* transformDock() const { return transformDock_; }
  ColorDock* colorDock() const { return colorDock_; }
  ViewActions* viewActions() const { return viewActions_; }
  SessionController* session() const { return session_; }
  SessionActions* sessionActions() const { return sessionActions_; }
  ParaViewActions* paraViewActions() const { return paraViewActions_; }
  InspectionActions* inspectionActions() const { return inspection_; }
  SessionDock* sessionDock() const { return sessionDock_; }
  DataTimeBar* dataTimeBar() const { return dataTime_; }
  FileReload* fileReload() const { return reload_; }
  QAction* action(const QString& objectName) const;
  QString statusMode() const;
  QString statusTriangles() const;
  // A status bar message, shortened to fit beside the permanent widgets.
  void showStatus(const QString& text, int ms);

  // Opens files on a worker thread (progress dialog with Cancel); errors are
  // shown in one dialog. `loadFinished` is emitted when done.
  void openFiles(const QStringList& files, bool asSeries = false);
  // The same, synchronously (batch-like start-up and tests). The files the
  // user started with are no undo step (`undoable` false): a Ctrl+Z must not
  // empty the scene they asked for.
  QStringList openFilesNow(const QStringList& files, bool undoable = true, bool asSeries = false);

  // Plays an event log on the active view (the --play-events of the window).
  bool playEventLog(const QString& path, QString* error);

signals:
  void loadFinished();

protected:
  void closeEvent(QCloseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

private:
  void createDocks();
  void createMenus();
  void connectView(RenderView* view);
  void onLoaded(MeshLoadResult* result, bool cancelled);
  void onObjectsChanged();
  void updateStatus();
  void showOpenDialog();
  void saveMeshAs();
  void saveScreenshot();
  void showShortcuts();
  void showAbout();
  void showErrors(const QString& title, const QStringList& errors);
  int currentObject() const;
  void updateTitle();
  void keepViewsLarge();
  void readSettings();
  void writeSettings();

  SceneDocument* document_;
  ViewArea* area_;
  SceneDock* sceneDock_ = nullptr;
  MeshInfoDock* infoDock_ = nullptr;
  TransformDock* transformDock_ = nullptr;
  ColorDock* colorDock_ = nullptr;
  ViewActions* viewActions_ = nullptr;
  SessionController* session_ = nullptr;
  SessionDock* sessionDock_ = nullptr;
  DataTimeBar* dataTime_ = nullptr;
  FileReload* reload_ = nullptr;
  SessionActions* sessionActions_ = nullptr;
  ParaViewActions* paraViewActions_ = nullptr;
  InspectionActions* inspection_ = nullptr;
  QMenu* recentMenu_ = nullptr;
  QMenu* viewMenu_ = nullptr;
  WindowStatusBar* status_ = nullptr;
  RecentFiles* recent_ = nullptr;
  ObjectActions* objectActions_ = nullptr;
  ViewKeyForwarder* keys_ = nullptr;
  int loadsRunning_ = 0;
  bool layoutRestored_ = false; // the saved dock layout was taken
  bool firstLayoutDone_ = false;
};

} // namespace qv
