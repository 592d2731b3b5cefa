# SPDX-License-Identifier: BSD-3-Clause
add_executable(test_gui gui_main.cpp test_main_window.cpp test_session_window.cpp
  test_window_defects.cpp test_window_journeys.cpp test_navigation_journey.cpp
  test_inspect_journey.cpp test_color_journey.cpp test_first_frame_window.cpp
  test_window_second_round.cpp test_colour_labels.cpp test_second_round_journeys.cpp
  test_undo_of_apply.cpp test_view_options_window.cpp
  test_view_commands.cpp test_open_collections.cpp test_solid_section_journey.cpp
  test_threshold_dock.cpp test_time_series_window.cpp)
target_link_libraries(test_gui PRIVATE quatview_widgets quatview_test_shapes Qt5::Test GTest::gtest
  VTK::IOXML VTK::IOLegacy VTK::FiltersGeneral VTK::FiltersSources VTK::FiltersCore)
target_include_directories(test_gui PRIVATE ${PROJECT_SOURCE_DIR}/tests/support
  ${PROJECT_SOURCE_DIR}/tests/series)
target_compile_definitions(test_gui PRIVATE QUATVIEW_EXECUTABLE="$<TARGET_FILE:quatview>"
  QUATVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" QUATVIEW_BINARY_DIR="${PROJECT_BINARY_DIR}")
quatview_target_options(test_gui)
gtest_add_tests(TARGET test_gui SOURCES test_main_window.cpp test_session_window.cpp
  test_window_defects.cpp test_window_journeys.cpp test_navigation_journey.cpp test_inspect_journey.cpp test_color_journey.cpp test_first_frame_window.cpp test_window_second_round.cpp test_colour_labels.cpp
  test_second_round_journeys.cpp test_undo_of_apply.cpp test_view_options_window.cpp
  test_view_commands.cpp test_open_collections.cpp test_solid_section_journey.cpp
  test_threshold_dock.cpp test_time_series_window.cpp TEST_PREFIX "test_gui." TEST_LIST gui_tests)
set_tests_properties(${gui_tests} PROPERTIES LABELS "gui" TIMEOUT 300)
quatview_mark_render_tests(${gui_tests})
# The journeys send real X input (xdotool): another test's window on the same
# X server would take their clicks and keys, so they run alone.
foreach(t IN LISTS gui_tests)
  if(t MATCHES "WindowJourney|WindowSecondRound")
    set_tests_properties(${t} PROPERTIES RUN_SERIAL TRUE LABELS "gui;xinput")
  endif()
endforeach()
