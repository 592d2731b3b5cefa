# SPDX-License-Identifier: BSD-3-Clause
# interactors: VTK interaction on top of rendering/ (the trackball style, object
# mode, picking and probing, key bindings, event logs, offscreen views and
# exports). No Qt.
add_library(quatview_interactors STATIC
  vtkQuatviewTrackballStyle.cpp
  RotationGesture.cpp
  PickLocators.cpp
  SurfacePick.cpp
  SurfaceProbe.cpp
  InspectionTools.cpp
  KeyBindings.cpp
  CommandRegistry.cpp
  CameraCommands.cpp
  EventRecorder.cpp
  EventPlayer.cpp
  ViewController.cpp
  ObjectManipulator.cpp
  ObjectMode.cpp
  OffscreenView.cpp
  SessionPlayback.cpp
  FrameExporter.cpp
)
target_include_directories(quatview_interactors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_interactors PUBLIC quatview_rendering quatview_data
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::InteractionWidgets
  VTK::FiltersCore VTK::IOImage VTK::IOMovie VTK::IOOggTheora)
quatview_target_options(quatview_interactors)
vtk_module_autoinit(TARGETS quatview_interactors MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
