# SPDX-License-Identifier: BSD-3-Clause
# What batch mode writes (data/batch): the state dump, the --info command.
quatview_add_gtest(test_batch_outputs
  SOURCES test_state_dump.cpp test_info_command.cpp
  LIBS quatview_batch quatview_mesh_testsupport quatview_test_shapes
  LABELS unit batch)
