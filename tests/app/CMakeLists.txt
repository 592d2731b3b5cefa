# SPDX-License-Identifier: BSD-3-Clause
# The quatview binary run as a user runs it in batch: trackball, images,
# object mode, sessions.
quatview_add_gtest(test_e2e_trackball
  SOURCES test_batch_trackball.cpp
  LIBS glm::glm nlohmann_json::nlohmann_json quatview_interactors
  LABELS e2e trackball
  RENDERS)
add_dependencies(test_e2e_trackball quatview)

quatview_add_gtest(test_e2e_images
  SOURCES test_images.cpp
  LIBS VTK::IOImage VTK::ImagingCore
  LABELS e2e image
  RENDERS)
add_dependencies(test_e2e_images quatview)

quatview_add_gtest(test_e2e_object_mode
  SOURCES test_batch_object_mode.cpp
  LIBS glm::glm nlohmann_json::nlohmann_json
  LABELS e2e object
  RENDERS)
add_dependencies(test_e2e_object_mode quatview)

quatview_add_gtest(test_e2e_session
  SOURCES test_batch_session.cpp
  LIBS glm::glm nlohmann_json::nlohmann_json
  LABELS e2e session
  RENDERS)
add_dependencies(test_e2e_session quatview)

quatview_add_gtest(test_e2e_desktop_launch
  SOURCES test_desktop_launch.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS e2e install
  DISPLAY)
add_dependencies(test_e2e_desktop_launch quatview)

quatview_add_gtest(test_e2e_navigation
  SOURCES test_navigation_modes.cpp
  LIBS glm::glm nlohmann_json::nlohmann_json
  LABELS e2e trackball
  RENDERS)
add_dependencies(test_e2e_navigation quatview)

quatview_add_gtest(test_e2e_inspect
  SOURCES test_batch_inspect.cpp
  LIBS glm::glm nlohmann_json::nlohmann_json quatview_fields VTK::IOImage VTK::ImagingCore
       VTK::IOXML VTK::FiltersGeneral
  LABELS e2e inspect
  RENDERS)
add_dependencies(test_e2e_inspect quatview)

quatview_add_gtest(test_e2e_fields
  SOURCES test_batch_fields.cpp
  LIBS nlohmann_json::nlohmann_json VTK::IOImage VTK::ImagingCore
  LABELS e2e fields
  RENDERS)
add_dependencies(test_e2e_fields quatview)

# --grid, --background and --projection in batch renders.
quatview_add_gtest(test_e2e_view_options
  SOURCES test_batch_view_options.cpp
  LIBS nlohmann_json::nlohmann_json VTK::IOImage
  LABELS e2e
  RENDERS)

# --save-mesh: the scene's meshes as they are at the end of a batch run.
quatview_add_gtest(test_e2e_save_mesh
  SOURCES test_batch_save_mesh.cpp
  LIBS glm::glm nlohmann_json::nlohmann_json VTK::IOXML VTK::CommonDataModel
  LABELS e2e mesh
  RENDERS)
add_dependencies(test_e2e_save_mesh quatview)
