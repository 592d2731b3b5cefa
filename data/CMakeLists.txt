# SPDX-License-Identifier: BSD-3-Clause
# data: everything below the rendering, one folder per concern. Includes name
# the folder ("math/Quaternion.h"), with data/ on the include path.
# May use GLM, OpenMesh and VTK's data model; never Qt, never rendering.
# The libraries make the layering a compile fact:
#   quatview_core     core/     the standard library only: the words every layer shares (ObjectId)
#   quatview_math     math/     GLM only (reference 9.1-9.6)
#   quatview_fileio   fileio/   the standard library only (atomic writes)
#   quatview_fields   fields/   the standard library only: arrays on a surface, their
#                               statistics and their colouring
#   quatview_inspect  inspect/  math + core: section planes and measurements as values
#   quatview_session  session/  core + math + inspect + fields + fileio + JSON: no OpenMesh, no VTK
#   quatview_mesh     mesh/     OpenMesh, VTK's data model: the mesh and its bridge to VTK
#   quatview_points   points/   mesh's face arrays: which vertices are drawn as points
#   quatview_formats  meshio/formats/  one parser per file format
#   quatview_meshio   meshio/   loading, writing, statistics
#   quatview_series   series/   meshio: which files a time series is, its steps loaded and cached
#   quatview_compute  compute/  fields computed from the geometry
#   quatview_scene    scene/    the objects on screen, their edits, a session's objects
#   quatview_view     view/     how a view shows the scene, as a value (ViewOptions)
#   quatview_batch    batch/    event logs, the state dump, the info command
#   quatview_paraview paraview/ the pvbatch hand-off
#   quatview_data     all of them (an interface library for the layers above)
find_package(nlohmann_json 3 REQUIRED)

add_library(quatview_core INTERFACE)
target_include_directories(quatview_core INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})

add_library(quatview_math STATIC
  math/Transforms.cpp
  math/Quaternion.cpp
  math/TrackballMath.cpp
  math/ViewPreset.cpp
  math/ObjectMath.cpp
  math/ShearScale.cpp
  math/QuatInterp.cpp
  math/NavigationMath.cpp
)
target_include_directories(quatview_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_math PUBLIC glm::glm)
# GLM needs its experimental extensions for gtx headers.
target_compile_definitions(quatview_math PUBLIC GLM_ENABLE_EXPERIMENTAL)
quatview_target_options(quatview_math)

add_library(quatview_fileio STATIC
  fileio/AtomicFile.cpp
  fileio/ScratchFile.cpp
  fileio/FileOutBuf.cpp
  fileio/ContainedPath.cpp
  fileio/FileBytes.cpp
)
target_include_directories(quatview_fileio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
quatview_target_options(quatview_fileio)

add_library(quatview_fields STATIC
  fields/FieldArray.cpp
  fields/FieldStats.cpp
  fields/Colormap.cpp
  fields/ColormapData.cpp
  fields/Coloring.cpp
  fields/FieldHistogram.cpp
  fields/ScaleTicks.cpp
  fields/Threshold.cpp
)
target_include_directories(quatview_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
quatview_target_options(quatview_fields)

add_library(quatview_inspect STATIC
  inspect/SectionPlane.cpp
  inspect/Measurement.cpp
)
target_link_libraries(quatview_inspect PUBLIC quatview_core quatview_math)
quatview_target_options(quatview_inspect)

add_library(quatview_session STATIC
  session/Session.cpp
  session/SessionInterpolation.cpp
  session/SessionJson.cpp
  session/SessionFrames.cpp
  session/CameraJson.cpp
  session/InspectJson.cpp
  session/ColoringJson.cpp
  session/OrbitSession.cpp
  session/SeriesJson.cpp
  session/SessionPaths.cpp
)
target_link_libraries(quatview_session PUBLIC quatview_core quatview_math quatview_inspect quatview_fields quatview_fileio
  nlohmann_json::nlohmann_json)
quatview_target_options(quatview_session)

# The folders on top of those, one library each, so a cycle between them
# is a link error and not a habit:
#   mesh ← meshio/formats ← meshio ← series ← scene ← batch, paraview;  mesh ← compute ← scene
set(vtk_data VTK::CommonCore VTK::CommonDataModel)

add_library(quatview_mesh STATIC
  mesh/Mesh.cpp
  mesh/FlatNormals.cpp
  mesh/FeatureNormals.cpp
  mesh/VertexClustering.cpp
  mesh/MeshBridge.cpp
  mesh/MeshTransform.cpp
  mesh/Primitives.cpp
  mesh/TriangleMeshBuilder.cpp
  mesh/PointIds.cpp
  mesh/FaceList.cpp
)
target_link_libraries(quatview_mesh PUBLIC quatview_math OpenMeshCore ${vtk_data} Threads::Threads)
quatview_target_options(quatview_mesh)

add_library(quatview_points STATIC
  points/FreePoints.cpp
)
target_link_libraries(quatview_points PUBLIC quatview_mesh)
quatview_target_options(quatview_points)

add_library(quatview_formats STATIC
  meshio/formats/TextScan.cpp
  meshio/formats/ArrayFaceCounts.cpp
  meshio/formats/ObjChunks.cpp
  meshio/formats/ObjParser.cpp
  meshio/formats/OffParser.cpp
  meshio/formats/PlyHeader.cpp
  meshio/formats/PlyValueReader.cpp
  meshio/formats/PlyParser.cpp
  meshio/formats/PlyCommonLayout.cpp
  meshio/formats/StlParser.cpp
  meshio/formats/OmParser.cpp
  meshio/formats/OmTopologyCheck.cpp
  meshio/formats/VtkMessageCapture.cpp
  meshio/formats/VtkLegacyReader.cpp
  meshio/formats/VtkPrecheck.cpp
  meshio/formats/VtkPolyhedronCheck.cpp
  meshio/formats/VtkSurface.cpp
  meshio/formats/VtkParser.cpp
  meshio/formats/VtkCollections.cpp
  meshio/formats/VtkPieces.cpp
)
target_link_libraries(quatview_formats PUBLIC quatview_mesh quatview_fields quatview_fileio
  PRIVATE VTK::IOLegacy VTK::IOXML VTK::IOXMLParser VTK::FiltersGeometry VTK::FiltersCore VTK::FiltersExtraction VTK::CommonMisc)
quatview_target_options(quatview_formats)

add_library(quatview_meshio STATIC
  meshio/MeshLoader.cpp
  meshio/MeshFileBytes.cpp
  meshio/MeshWriter.cpp
  meshio/PlyWriter.cpp
  meshio/VtkXmlBytes.cpp
  meshio/MeshInfo.cpp
  meshio/MeshInfoJson.cpp
  meshio/MeshFormats.cpp
  meshio/CanonicalCopy.cpp
  meshio/DirectBuild.cpp
  meshio/FieldTransfer.cpp
)
target_link_libraries(quatview_meshio PUBLIC quatview_formats quatview_mesh quatview_fields
  quatview_fileio nlohmann_json::nlohmann_json PRIVATE VTK::IOXML VTK::IOLegacy)
quatview_target_options(quatview_meshio)

add_library(quatview_series STATIC
  series/SeriesFiles.cpp
  series/StepTimeValue.cpp
  series/StepCache.cpp
  series/SeriesRange.cpp
)
target_link_libraries(quatview_series PUBLIC quatview_meshio quatview_formats quatview_fileio
  nlohmann_json::nlohmann_json Threads::Threads)
quatview_target_options(quatview_series)

add_library(quatview_compute STATIC
  compute/ComputedFields.cpp
  compute/Curvature.cpp
  compute/DistanceField.cpp
)
target_link_libraries(quatview_compute PUBLIC quatview_mesh quatview_fields
  PRIVATE VTK::CommonDataModel)
quatview_target_options(quatview_compute)

add_library(quatview_scene STATIC
  scene/Scene.cpp
  scene/MeshBuild.cpp
  scene/SceneColoring.cpp
  scene/SceneThreshold.cpp
  scene/GeometryEdit.cpp
  scene/SessionScene.cpp
  scene/SceneMeshSave.cpp
  scene/FileObjects.cpp
  scene/SceneTime.cpp
  scene/SceneReload.cpp
)
target_link_libraries(quatview_scene PUBLIC quatview_meshio quatview_series quatview_compute quatview_inspect
  quatview_session quatview_mesh quatview_fields)
quatview_target_options(quatview_scene)

add_library(quatview_view STATIC
  view/ViewOptions.cpp
)
target_link_libraries(quatview_view PUBLIC quatview_math quatview_scene)
quatview_target_options(quatview_view)

add_library(quatview_batch STATIC
  batch/EventLog.cpp
  batch/StateDump.cpp
  batch/InfoCommand.cpp
  batch/SeriesInfo.cpp
)
target_link_libraries(quatview_batch PUBLIC quatview_scene quatview_session)
quatview_target_options(quatview_batch)

add_library(quatview_paraview STATIC
  paraview/ParaViewExport.cpp
)
target_link_libraries(quatview_paraview PUBLIC quatview_scene quatview_session quatview_meshio)
quatview_target_options(quatview_paraview)

# Everything below the rendering, for the layers above.
add_library(quatview_data INTERFACE)
target_link_libraries(quatview_data INTERFACE quatview_batch quatview_paraview quatview_view quatview_scene
  quatview_meshio quatview_series quatview_compute quatview_formats quatview_points quatview_mesh)

# The pvbatch script is a Python file of its own (tools can read and check
# it); the build embeds its text for exportParaViewScript.
set(render_session_py ${CMAKE_CURRENT_SOURCE_DIR}/paraview/render_session.py)
set(render_session_h ${CMAKE_CURRENT_BINARY_DIR}/generated/paraview/RenderSessionScript.h)
add_custom_command(OUTPUT ${render_session_h}
  COMMAND ${CMAKE_COMMAND} -DIN=${render_session_py} -DOUT=${render_session_h}
          -DNAME=kRenderSessionScript -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${render_session_py} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding paraview/render_session.py")
target_sources(quatview_paraview PRIVATE ${render_session_h})
target_include_directories(quatview_paraview PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
