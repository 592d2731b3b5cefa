# SPDX-License-Identifier: BSD-3-Clause
# Fields computed from the geometry (issue 15): curvature, quality, area, distance.
quatview_add_gtest(test_computed_fields
  SOURCES test_computed_fields.cpp
  LIBS quatview_data quatview_test_shapes
  LABELS unit fields)
