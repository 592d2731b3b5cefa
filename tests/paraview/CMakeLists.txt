# SPDX-License-Identifier: BSD-3-Clause
# The ParaView hand-off (data/paraview/ParaViewExport.h, docs/scaling.md): the
# generated pvbatch script against quatview's cameras and silhouettes. The
# pvbatch tests skip without ParaView (scripts/setup-paraview.sh installs it);
# QUATVIEW_REQUIRE_PARAVIEW=1 makes that a failure.
quatview_add_gtest(test_paraview_export
  SOURCES test_paraview_export.cpp test_paraview_render.cpp test_paraview_series.cpp
  LIBS quatview_data quatview_test_shapes VTK::RenderingCore VTK::RenderingOpenGL2 VTK::IOImage
       VTK::IOXML VTK::FiltersGeneral nlohmann_json::nlohmann_json
  LABELS paraview
  DISPLAY)
vtk_module_autoinit(TARGETS test_paraview_export MODULES VTK::RenderingOpenGL2)
target_include_directories(test_paraview_export PRIVATE ${PROJECT_SOURCE_DIR}/tests/series)
target_link_libraries(test_paraview_export PRIVATE VTK::IOLegacy VTK::FiltersSources VTK::FiltersCore)

# The pvbatch script is plain Python: it must compile as it is in the tree
# (byte code goes to the build folder, not the sources).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME paraview.render_session_py_compiles
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPYCACHEPREFIX=${PROJECT_BINARY_DIR}/pycache
            ${Python3_EXECUTABLE} -m py_compile ${PROJECT_SOURCE_DIR}/data/paraview/render_session.py)
  set_tests_properties(paraview.render_session_py_compiles PROPERTIES LABELS "paraview;unit")
endif()
