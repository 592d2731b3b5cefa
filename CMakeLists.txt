# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.16)
# Debian's VTK needs the C language and MPI found before VTK (its VTK::mpi target).
project(quatview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every library quatview links is a Debian system library (ours are static),
# so the build tree needs no RPATH. CMake's would be MPI's directory plus an
# empty entry (room for install-time rewriting), which ld.so reads as the
# current directory: every library was looked for in ~14 places (443 failed
# opens before main), the first of them wherever quatview was started from.
set(CMAKE_SKIP_BUILD_RPATH ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(QUATVIEW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QUATVIEW_BUILD_TESTS "Build the test suite" ON)
option(QUATVIEW_BUILD_BENCH "Build the Google Benchmark programs" ON)

include(cmake/QuatviewTargets.cmake)

find_package(MPI COMPONENTS C REQUIRED)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonMath CommonTransforms
  FiltersCore FiltersExtraction FiltersSources FiltersGeneral FiltersModeling FiltersHybrid
  IOPLY IOGeometry IOLegacy IOXML IOXMLParser FiltersGeometry IOImage IOMovie IOOggTheora ImagingCore
  RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
  InteractionStyle InteractionWidgets GUISupportQt TestingRendering)
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Concurrent Test)
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(data)
add_subdirectory(rendering)
add_subdirectory(interactors)
add_subdirectory(widgets)
add_subdirectory(app)
include(cmake/QuatviewInstall.cmake)

if(QUATVIEW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
