# SPDX-License-Identifier: BSD-3-Clause
# rendering: how a view draws the scene, on top of data/: per object an
# ObjectView and its representations (surface, level-of-detail stand-ins,
# guides), the section plane's clipping and outline, measurements, the colour
# bar, the ground grid, screenshots. VTK rendering only: no interaction (that
# is interactors/), no Qt.
add_library(quatview_rendering STATIC
  SceneRenderer.cpp
  ObjectView.cpp
  FeatureSurface.cpp
  FlatSurface.cpp
  ThresholdSurface.cpp
  SurfaceRepresentation.cpp
  SectionCutRepresentation.cpp
  LodProxyRepresentation.cpp
  PointSampleRepresentation.cpp
  GuideRepresentation.cpp
  EdgeLinesRepresentation.cpp
  PointCloudRepresentation.cpp
  GroundGrid.cpp
  LevelOfDetail.cpp
  SurfaceColoring.cpp
  ColorBar.cpp
  SectionPlaneOutline.cpp
  MeasurementActors.cpp
  vtkQuatviewSurfaceMapper.cpp
  Screenshot.cpp
)
target_include_directories(quatview_rendering PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_rendering PUBLIC quatview_data
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingAnnotation VTK::RenderingFreeType
  VTK::FiltersCore VTK::FiltersSources VTK::FiltersModeling VTK::IOImage)
quatview_target_options(quatview_rendering)
vtk_module_autoinit(TARGETS quatview_rendering MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
