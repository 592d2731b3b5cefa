# SPDX-License-Identifier: BSD-3-Clause
# Reliability under failure and over time.
# Failed writes (label reliability): a full disk (a tiny tmpfs), a read-only
# folder and RLIMIT_FSIZE must leave the old file intact and name the file.
# The mounts need root; without it those tests skip with a message.
quatview_add_gtest(test_failed_writes
  SOURCES test_failed_writes.cpp
  LIBS quatview_data quatview_test_shapes
  LABELS reliability)

# The real executable's screenshot and state dump (needs an X display).
quatview_add_gtest(test_failed_batch_writes
  SOURCES test_failed_batch_writes.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS reliability
  RENDERS)
add_dependencies(test_failed_batch_writes quatview)

# Soak (label soak): memory stays flat and the math does not drift.
quatview_add_gtest(test_soak
  SOURCES test_soak.cpp
  LIBS quatview_data quatview_test_shapes
  LABELS soak)

# The real camera style under 10^6 random events (draws once, so RENDERS).
quatview_add_gtest(test_soak_style
  SOURCES test_soak_style.cpp
  LIBS quatview_interactors
  LABELS soak
  RENDERS)
vtk_module_autoinit(TARGETS test_soak_style MODULES VTK::RenderingOpenGL2)
