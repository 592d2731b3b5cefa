# SPDX-License-Identifier: BSD-3-Clause
# How a view draws the scene (rendering/), in offscreen views.
# The level-of-detail proxy while dragging.
quatview_add_gtest(test_level_of_detail
  SOURCES test_level_of_detail.cpp
  LIBS quatview_interactors quatview_test_shapes
  LABELS rendering lod
  RENDERS)
vtk_module_autoinit(TARGETS test_level_of_detail MODULES VTK::RenderingOpenGL2)

# The surface mapper builds its triangle indices only when the cells change.
quatview_add_gtest(test_surface_mapper
  SOURCES test_surface_mapper.cpp
  LIBS quatview_interactors quatview_test_shapes
  LABELS rendering fields
  RENDERS)
vtk_module_autoinit(TARGETS test_surface_mapper MODULES VTK::RenderingOpenGL2)

# Each view colours its own copy of a surface: the scene's data and the
# other views are untouched.
quatview_add_gtest(test_view_coloring
  SOURCES test_view_coloring.cpp
  LIBS quatview_interactors quatview_test_shapes
  LABELS rendering fields
  RENDERS)
vtk_module_autoinit(TARGETS test_view_coloring MODULES VTK::RenderingOpenGL2)

# The solid section: a volume cut by the section plane shows its inside.
quatview_add_gtest(test_solid_section
  SOURCES test_solid_section.cpp
  LIBS quatview_interactors quatview_test_shapes VTK::IOXML VTK::FiltersGeneral
  LABELS rendering inspect
  RENDERS)
vtk_module_autoinit(TARGETS test_solid_section MODULES VTK::RenderingOpenGL2)

# Normals split at the feature angle: the view's copy of a surface.
quatview_add_gtest(test_feature_surface
  SOURCES test_feature_surface.cpp
  LIBS quatview_interactors quatview_test_shapes
  LABELS rendering mesh)

# A box's faces shade flat and fandisk's creases are sharp (feature angle).
quatview_add_gtest(test_feature_shading
  SOURCES test_feature_shading.cpp
  LIBS quatview_interactors quatview_test_shapes
  LABELS rendering mesh
  RENDERS)
vtk_module_autoinit(TARGETS test_feature_shading MODULES VTK::RenderingOpenGL2)

# Point clouds drawn as points: colours, snapping, clipping, drag sample.
quatview_add_gtest(test_point_cloud
  SOURCES test_point_cloud.cpp
  LIBS quatview_interactors quatview_test_shapes
  LABELS rendering points
  RENDERS)
vtk_module_autoinit(TARGETS test_point_cloud MODULES VTK::RenderingOpenGL2)
