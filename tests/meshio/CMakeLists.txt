# SPDX-License-Identifier: BSD-3-Clause
# Hand-written mesh files, hostile-input cases and VTK comparisons, shared by
# the tests and by the program that prints docs/reliability.md's table.
add_library(quatview_mesh_testsupport STATIC MeshFiles.cpp HostileCases.cpp CollectionCases.cpp
  AppendedCases.cpp BoundaryCases.cpp VtkTestDatasets.cpp
  AcceptedCases.cpp
  VtkReference.cpp)
target_include_directories(quatview_mesh_testsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_mesh_testsupport PUBLIC quatview_data quatview_test_shapes VTK::IOPLY
  VTK::IOGeometry)
quatview_target_options(quatview_mesh_testsupport)

quatview_add_gtest(test_mesh
  SOURCES test_mesh_loading.cpp test_mesh_hostile.cpp test_mesh_public.cpp test_mesh_info.cpp
          test_mesh_writer.cpp test_mesh_transform.cpp test_triangle_builder.cpp
          test_mesh_fields.cpp test_mesh_draft.cpp test_mesh_bridge.cpp test_ply_layouts.cpp
          test_mesh_file_bytes.cpp test_vertex_clustering.cpp test_mesh_info_paths.cpp
          test_vtk_legacy_types.cpp test_vtu_polyhedra.cpp
          test_structured_datasets.cpp test_vtk_collections.cpp test_contained_path.cpp
          test_feature_normals.cpp test_obj_chunks.cpp test_off_arrays.cpp
  LIBS quatview_mesh_testsupport quatview_data VTK::IOPLY VTK::IOGeometry VTK::IOLegacy VTK::IOXML
       VTK::FiltersCore VTK::FiltersExtraction VTK::FiltersGeneral VTK::FiltersSources VTK::ImagingCore
  LABELS unit mesh)

# Prints the table of docs/reliability.md from the loader's real messages:
#   mesh_reliability_table > table.md
add_executable(mesh_reliability_table reliability_table.cpp)
target_link_libraries(mesh_reliability_table PRIVATE quatview_mesh_testsupport)
quatview_target_options(mesh_reliability_table)
