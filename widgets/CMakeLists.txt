# SPDX-License-Identifier: BSD-3-Clause
# widgets: the Qt user interface on top of interactors/.
set(CMAKE_AUTOMOC ON)
add_library(quatview_widgets STATIC
  SceneDocument.cpp
  MeshLoadJob.cpp
  RenderView.cpp
  ViewArea.cpp
  ViewActions.cpp
  SceneDock.cpp
  MeshInfoDock.cpp
  ColorDock.cpp
  ThresholdBox.cpp
  FieldHistogramView.cpp
  TransformDock.cpp
  SessionController.cpp
  SessionDock.cpp
  DataTimeBar.cpp
  FileReload.cpp
  SessionActions.cpp
  ExportDialog.cpp
  OrbitDialog.cpp
  ViewKeyForwarder.cpp
  ParaViewActions.cpp
  InspectionEdits.cpp
  InspectionActions.cpp
  MeasurementsDock.cpp
  WindowStatusBar.cpp
  ObjectActions.cpp
  QuitQuestion.cpp
  RecentFiles.cpp
  MainWindow.cpp
)
target_include_directories(quatview_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_widgets PUBLIC quatview_interactors Qt5::Widgets Qt5::Concurrent VTK::GUISupportQt)
quatview_target_options(quatview_widgets)
