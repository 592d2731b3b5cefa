# SPDX-License-Identifier: BSD-3-Clause
# Time series (data/series): which files a series is, its steps cached, the
# scene following the data time, and the command line on series VTK wrote.
quatview_add_gtest(test_series
  SOURCES test_series_files.cpp test_step_cache.cpp test_scene_time.cpp
  LIBS quatview_data VTK::IOXML VTK::IOLegacy VTK::FiltersSources VTK::FiltersCore
  LABELS unit series mesh)

quatview_add_gtest(test_series_batch
  SOURCES test_series_batch.cpp
  LIBS quatview_data VTK::IOXML VTK::IOLegacy VTK::IOImage VTK::FiltersSources VTK::FiltersCore
  LABELS e2e series batch
  RENDERS)
add_dependencies(test_series_batch quatview)
