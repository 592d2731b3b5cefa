# SPDX-License-Identifier: BSD-3-Clause
# The scene and its edits (data/scene), without a window or a view.
quatview_add_gtest(test_scene
  SOURCES test_geometry_edit.cpp test_session_scene.cpp
  LIBS quatview_scene quatview_test_shapes
  LABELS unit scene)
