# SPDX-License-Identifier: BSD-3-Clause
# The camera-session model: key frames, interpolation, cycles, the file format.
# VTK::CommonMath provides vtkQuaternionInterpolator, the independent reference.
quatview_add_gtest(test_session
  SOURCES test_quat_interp.cpp test_session_interpolation.cpp test_session_cycles.cpp
          test_session_json.cpp
  LIBS quatview_session VTK::CommonMath
  LABELS unit session)
