# SPDX-License-Identifier: BSD-3-Clause
# View options as values (data/view).
quatview_add_gtest(test_view
  SOURCES test_view_options.cpp
  LIBS quatview_view
  LABELS unit)
