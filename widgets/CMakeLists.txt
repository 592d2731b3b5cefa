# widgets: the Qt user interface on top of interactors/.
set(CMAKE_AUTOMOC ON)
add_library(quatview_widgets STATIC
  SceneDocument.cpp
  RenderView.cpp
  MainWindow.cpp
)
target_include_directories(quatview_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_widgets PUBLIC quatview_interactors Qt5::Widgets VTK::GUISupportQt)
quatview_target_options(quatview_widgets)
