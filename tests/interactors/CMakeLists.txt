# SPDX-License-Identifier: BSD-3-Clause
# The view's key and gesture table against the style, the help and the README.
quatview_add_gtest(test_key_bindings
  SOURCES test_key_bindings.cpp
  LIBS quatview_interactors
  LABELS unit interactors
  RENDERS)

# Spin speed per second, whatever the timer's rate.
quatview_add_gtest(test_spin_timing
  SOURCES test_spin_timing.cpp
  LIBS quatview_interactors nlohmann_json::nlohmann_json
  LABELS interactors trackball
  RENDERS)
vtk_module_autoinit(TARGETS test_spin_timing MODULES VTK::RenderingOpenGL2)

# A file's first frame from its arrays is the frame of its built mesh.
quatview_add_gtest(test_first_frame
  SOURCES test_first_frame.cpp
  LIBS quatview_interactors quatview_test_shapes quatview_mesh_testsupport
  LABELS interactors mesh
  RENDERS)
vtk_module_autoinit(TARGETS test_first_frame MODULES VTK::RenderingOpenGL2)

# Each row of the gesture table performed on the style: the camera changes as
# the row's gesture says.
quatview_add_gtest(test_gestures
  SOURCES test_gestures.cpp
  LIBS quatview_interactors
  LABELS unit interactors trackball
  RENDERS)

# Cell locators for picks on big surfaces: the same hits as the picker's own
# loop, built once per surface.
quatview_add_gtest(test_pick_locators
  SOURCES test_pick_locators.cpp
  LIBS quatview_interactors
  LABELS interactors inspect
  RENDERS)
vtk_module_autoinit(TARGETS test_pick_locators MODULES VTK::RenderingOpenGL2)
