# SPDX-License-Identifier: BSD-3-Clause
find_package(GTest REQUIRED)
include(GoogleTest)

# Where tests may find public meshes; tests skip with a message when absent.
get_filename_component(QUATVIEW_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" ABSOLUTE)

# In the sanitizer build, processes that render run without LeakSanitizer:
# Mesa's llvmpipe keeps JIT allocations that LSan reports as leaks with frames
# it cannot name (so no suppression can target them). Address and undefined
# behaviour checks stay on there; every other test keeps leak detection.
set(QUATVIEW_RENDER_TEST_ENV "")
if(QUATVIEW_SANITIZE)
  set(QUATVIEW_RENDER_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=0")
endif()
function(quatview_mark_render_tests)
  if(QUATVIEW_RENDER_TEST_ENV)
    set_tests_properties(${ARGN} PROPERTIES ENVIRONMENT "${QUATVIEW_RENDER_TEST_ENV}")
  endif()
endfunction()

# quatview_add_gtest(NAME SOURCES a.cpp b.cpp LIBS lib... LABELS l1 l2 [RENDERS])
# Every TEST() becomes its own CTest entry carrying the labels. RENDERS tests
# draw with OpenGL (an X server: CTest runs under xvfb-run).
function(quatview_add_gtest name)
  cmake_parse_arguments(ARG "RENDERS;DISPLAY" "" "SOURCES;LIBS;LABELS" ${ARGN})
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
  if(ARG_RENDERS OR ARG_DISPLAY)
    quatview_mark_render_tests(${tests})
  endif()
endfunction()

# Shapes known by construction, for the tests only (not in quatview_data).
add_library(quatview_test_shapes STATIC support/TestShapes.cpp)
target_include_directories(quatview_test_shapes PUBLIC ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(quatview_test_shapes PUBLIC quatview_data)
quatview_target_options(quatview_test_shapes)

add_subdirectory(math)
add_subdirectory(fields)
add_subdirectory(inspect)
add_subdirectory(scene)
add_subdirectory(view)
add_subdirectory(meshio)
add_subdirectory(points)
add_subdirectory(series)
add_subdirectory(compute)
add_subdirectory(rendering)
add_subdirectory(interactors)
add_subdirectory(app)
add_subdirectory(session)
add_subdirectory(batch)
add_subdirectory(widgets)
add_subdirectory(fuzz)
add_subdirectory(reliability)

if(QUATVIEW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(paraview)
add_subdirectory(install)

# Every source file carries the licence's SPDX line (LICENSE).
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
  add_test(NAME lint.spdx COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-spdx.sh)
  set_tests_properties(lint.spdx PROPERTIES LABELS "unit;lint")
endif()
