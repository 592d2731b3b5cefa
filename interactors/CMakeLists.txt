# interactors: VTK rendering and interaction on top of data/. No Qt.
add_library(quatview_interactors STATIC
  SceneRenderer.cpp
  LevelOfDetail.cpp
  vtkQuatviewTrackballStyle.cpp
  RotationGesture.cpp
  SurfacePick.cpp
  SectionPlaneOutline.cpp
  MeasurementActors.cpp
  SurfaceProbe.cpp
  SurfaceColoring.cpp
  ColorBar.cpp
  vtkQuatviewSurfaceMapper.cpp
  InspectionTools.cpp
  KeyBindings.cpp
  EventRecorder.cpp
  EventPlayer.cpp
  ViewController.cpp
  Screenshot.cpp
  ObjectManipulator.cpp
  ObjectMode.cpp
  OffscreenView.cpp
  SessionPlayback.cpp
  FrameExporter.cpp
)
target_include_directories(quatview_interactors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_interactors PUBLIC quatview_data
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingAnnotation
  VTK::InteractionWidgets VTK::RenderingFreeType VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOImage
  VTK::IOMovie VTK::IOOggTheora)
quatview_target_options(quatview_interactors)
vtk_module_autoinit(TARGETS quatview_interactors MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)
