# SPDX-License-Identifier: BSD-3-Clause
# Which vertices are drawn as points (data/points), and files of points as
# users have them: loaded, described by --info, drawn (tests/rendering).
quatview_add_gtest(test_points
  SOURCES test_free_points.cpp
  LIBS quatview_data quatview_mesh_testsupport
  LABELS unit points mesh)
