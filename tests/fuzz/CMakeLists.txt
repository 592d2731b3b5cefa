# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing (docs/fuzzing.md).
# Always built: test_fuzz_regressions (label fuzz-regression), which replays
# tests/fuzz/regressions/<target>/* and the seed corpora through the fuzz
# entry points as plain calls, and gen_corpus, which writes the seeds.
# With QUATVIEW_FUZZ=ON and clang: the libFuzzer targets. Configure that build
# folder with -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link,address,undefined so
# quatview_data is instrumented as well; scripts/run-fuzzers.sh does it all.
option(QUATVIEW_FUZZ "Build the libFuzzer targets (clang only; see docs/fuzzing.md)" OFF)

# The entry points: quatview's parsers and the promises checked on their results.
# The session parser's needs no meshes: it links quatview_session alone.
add_library(quatview_fuzz_session STATIC FuzzSessionEntry.cpp)
target_include_directories(quatview_fuzz_session PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_fuzz_session PUBLIC quatview_session)
quatview_target_options(quatview_fuzz_session)
add_library(quatview_fuzz_entry STATIC FuzzEntryPoints.cpp)
target_include_directories(quatview_fuzz_entry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_fuzz_entry PUBLIC quatview_data quatview_fuzz_session)
quatview_target_options(quatview_fuzz_entry)

# The seed inputs, made from tests/meshio's cases, the writers and docs/sessions.md.
add_library(quatview_fuzz_seeds STATIC CorpusSeeds.cpp DatasetSeeds.cpp)
target_link_libraries(quatview_fuzz_seeds PUBLIC quatview_fuzz_entry quatview_mesh_testsupport
  PRIVATE VTK::IOLegacy VTK::IOXML VTK::FiltersCore)
quatview_target_options(quatview_fuzz_seeds)

add_executable(gen_corpus gen_corpus.cpp)
target_link_libraries(gen_corpus PRIVATE quatview_fuzz_seeds)
target_compile_definitions(gen_corpus PRIVATE QUATVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
quatview_target_options(gen_corpus)

quatview_add_gtest(test_fuzz_regressions
  SOURCES test_fuzz_regressions.cpp
  LIBS quatview_fuzz_seeds quatview_fuzz_entry
  LABELS fuzz-regression)

if(QUATVIEW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "QUATVIEW_FUZZ needs clang for libFuzzer (this is ${CMAKE_CXX_COMPILER_ID}); "
                    "the fuzz targets are not built. See docs/fuzzing.md.")
  else()
    if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
      message(WARNING "QUATVIEW_FUZZ: CMAKE_CXX_FLAGS lacks -fsanitize=fuzzer-no-link,address,undefined, "
                      "so quatview_data is neither instrumented for coverage nor checked by the sanitizers")
    endif()
    foreach(target fuzz_mesh_loader fuzz_session_parser fuzz_event_log)
      add_executable(${target} ${target}.cpp)
      if(target STREQUAL "fuzz_session_parser")
        target_link_libraries(${target} PRIVATE quatview_fuzz_session)
      else()
        target_link_libraries(${target} PRIVATE quatview_fuzz_entry)
      endif()
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      quatview_target_options(${target})
    endforeach()
    # One target per XML dataset type, and the legacy structured datasets.
    set(dataset_targets)
    foreach(ext vtp vtu vti vts vtr pvtu vtm pvd series)
      add_executable(fuzz_${ext} fuzz_format.cpp)
      target_compile_definitions(fuzz_${ext} PRIVATE QUATVIEW_FUZZ_EXTENSION="${ext}")
      list(APPEND dataset_targets fuzz_${ext})
    endforeach()
    add_executable(fuzz_vtk_structured fuzz_vtk_structured.cpp)
    list(APPEND dataset_targets fuzz_vtk_structured)
    foreach(target ${dataset_targets})
      target_link_libraries(${target} PRIVATE quatview_fuzz_entry)
      target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
      quatview_target_options(${target})
    endforeach()
    add_custom_target(fuzz_targets DEPENDS fuzz_mesh_loader fuzz_session_parser fuzz_event_log
                                           ${dataset_targets} gen_corpus)
  endif()
endif()
