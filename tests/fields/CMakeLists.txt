# SPDX-License-Identifier: BSD-3-Clause
# Values on a surface and their colouring: scales, ticks, categories. The
# fields library alone (the standard library), no mesh and no rendering.
quatview_add_gtest(test_fields
  SOURCES test_color_scale.cpp test_scale_ticks.cpp
  LIBS quatview_fields
  LABELS unit fields)
