# SPDX-License-Identifier: BSD-3-Clause
# Section planes and measurements as values (data/inspect), and their place
# in sessions (interpolation, the file).
quatview_add_gtest(test_inspect
  SOURCES test_inspect_values.cpp
  LIBS quatview_inspect quatview_session
  LABELS unit inspect)
