# SPDX-License-Identifier: BSD-3-Clause
quatview_add_gtest(test_math
  SOURCES test_transforms.cpp test_quaternion.cpp test_object_math.cpp test_trackball_math.cpp
          test_navigation_math.cpp
  LIBS quatview_math VTK::CommonMath VTK::CommonTransforms
  LABELS unit math)
