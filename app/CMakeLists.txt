# SPDX-License-Identifier: BSD-3-Clause
# app: command line, batch mode and the quatview executable.
add_library(quatview_app STATIC
  AppOptions.cpp
  Application.cpp
  BatchRunner.cpp
  MallocArenas.cpp
  ParaViewCommand.cpp
  StartupProfile.cpp
)
target_include_directories(quatview_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_app PUBLIC quatview_widgets)
quatview_target_options(quatview_app)

add_executable(quatview main.cpp)
if(NOT QUATVIEW_SANITIZE)
  # Big C++ blocks on transparent huge pages (HugePageNew.cpp); the
  # sanitizers keep their own operator new.
  target_sources(quatview PRIVATE HugePageNew.cpp)
endif()
target_link_libraries(quatview PRIVATE quatview_app)
quatview_target_options(quatview)
set_target_properties(quatview PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
