# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks against the peers (issue 8): Google Benchmark programs, the input
# generator and the helpers run_benchmarks.sh uses. Not CTest tests.
find_package(benchmark REQUIRED)

set(QUATVIEW_BENCH_INPUTS "${PROJECT_BINARY_DIR}/bench-inputs")

function(quatview_add_bench name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
    ${PROJECT_SOURCE_DIR}/tests/support)
  target_compile_definitions(${name} PRIVATE
    QUATVIEW_BENCH_DEFAULT_INPUTS="${QUATVIEW_BENCH_INPUTS}"
    QUATVIEW_EXECUTABLE="$<TARGET_FILE:quatview>")
  quatview_target_options(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endfunction()

quatview_add_bench(make_inputs SOURCES make_inputs.cpp)

quatview_add_bench(bench_load SOURCES bench_load.cpp
  LIBS quatview_data VTK::IOPLY VTK::IOGeometry benchmark::benchmark)

quatview_add_bench(bench_convert SOURCES bench_convert.cpp
  LIBS quatview_data VTK::FiltersCore benchmark::benchmark)

quatview_add_bench(bench_transform SOURCES bench_transform.cpp
  LIBS quatview_data benchmark::benchmark)

quatview_add_bench(bench_orbit SOURCES bench_orbit.cpp
  LIBS quatview_interactors VTK::FiltersCore VTK::InteractionStyle benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_orbit MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

quatview_add_bench(bench_peak SOURCES bench_peak.cpp LIBS quatview_data)

quatview_add_bench(bench_report SOURCES bench_report.cpp LIBS nlohmann_json::nlohmann_json)

quatview_add_bench(bench_fields SOURCES bench_fields.cpp
  LIBS quatview_data VTK::FiltersGeneral VTK::FiltersCore benchmark::benchmark)

quatview_add_bench(bench_recolor SOURCES bench_recolor.cpp
  LIBS quatview_interactors benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_recolor MODULES
  VTK::RenderingOpenGL2 VTK::InteractionStyle VTK::RenderingFreeType)

quatview_add_bench(bench_section_cut SOURCES bench_section_cut.cpp
  LIBS quatview_rendering quatview_test_shapes VTK::FiltersGeneral benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_section_cut MODULES VTK::RenderingOpenGL2)

quatview_add_bench(bench_feature_normals SOURCES bench_feature_normals.cpp
  LIBS quatview_data VTK::FiltersCore benchmark::benchmark)

quatview_add_bench(bench_cloud_orbit SOURCES bench_cloud_orbit.cpp
  LIBS quatview_rendering benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_cloud_orbit MODULES VTK::RenderingOpenGL2)

# Playing a time series through its cache (bench_series.sh, beside pvbatch).
quatview_add_bench(bench_series_play SOURCES bench_series_play.cpp LIBS quatview_data)

quatview_add_bench(bench_probe SOURCES bench_probe.cpp
  LIBS quatview_interactors benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_probe MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)

quatview_add_bench(bench_first_drag SOURCES bench_first_drag.cpp
  LIBS quatview_interactors benchmark::benchmark)
vtk_module_autoinit(TARGETS bench_first_drag MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType)
