find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests may find public meshes; tests skip with a message when absent.
get_filename_component(QUATVIEW_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

# quatview_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib... LABELS l1 l2 [DISPLAY])
# Every TEST() becomes its own CTest entry carrying the labels. DISPLAY tests
# need an X server: CTest runs them under the xvfb-run the suite is started in.
function(quatview_add_gtest name)
  cmake_parse_arguments(ARG "DISPLAY" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    QUATVIEW_SHARED_DIR="${QUATVIEW_SHARED_DIR}"
    QUATVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    QUATVIEW_BINARY_DIR="${PROJECT_BINARY_DIR}"
    QUATVIEW_EXECUTABLE="$<TARGET_FILE:quatview>")
  quatview_target_options(${name})
  # gtest_add_tests reads the TEST() macros from the sources, so each test is
  # its own CTest entry, and the label list reaches it intact.
  gtest_add_tests(TARGET ${name} SOURCES ${ARG_SOURCES} TEST_PREFIX "${name}." TEST_LIST tests)
  set_tests_properties(${tests} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 300)
endfunction()

add_subdirectory(unit)
add_subdirectory(mesh)
add_subdirectory(e2e)
add_subdirectory(session)
add_subdirectory(gui)
