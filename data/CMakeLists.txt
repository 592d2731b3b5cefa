# data: everything below the rendering, one folder per concern. Includes name
# the folder ("math/Quaternion.h"), with data/ on the include path.
# May use GLM, OpenMesh and VTK's data model; never Qt, never rendering.
# The libraries make the layering a compile fact:
#   quatview_math     math/     GLM only (reference 9.1-9.6)
#   quatview_fileio   fileio/   the standard library only (atomic writes)
#   quatview_fields   fields/   the standard library only: arrays on a surface, their
#                               statistics and their colouring
#   quatview_inspect  inspect/  math: section planes and measurements as values
#   quatview_session  session/  math + inspect + fields + fileio + JSON: no OpenMesh, no VTK
#   quatview_data     mesh/ meshio/ compute/ scene/ batch/ paraview/, on top of those
find_package(nlohmann_json 3 REQUIRED)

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
)
target_include_directories(quatview_fields PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
quatview_target_options(quatview_fields)

add_library(quatview_inspect STATIC
  inspect/SectionPlane.cpp
  inspect/Measurement.cpp
)
target_link_libraries(quatview_inspect PUBLIC quatview_math)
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
)
target_link_libraries(quatview_session PUBLIC quatview_math quatview_inspect quatview_fields quatview_fileio
  nlohmann_json::nlohmann_json)
quatview_target_options(quatview_session)

add_library(quatview_data STATIC
  mesh/Mesh.cpp
  mesh/FlatNormals.cpp
  mesh/VertexClustering.cpp
  mesh/MeshBridge.cpp
  mesh/MeshTransform.cpp
  mesh/Primitives.cpp
  mesh/TriangleMeshBuilder.cpp
  mesh/PointIds.cpp
  mesh/FaceList.cpp
  meshio/MeshLoader.cpp
  meshio/MeshFileBytes.cpp
  meshio/MeshWriter.cpp
  meshio/MeshInfo.cpp
  meshio/MeshInfoJson.cpp
  meshio/MeshValidator.cpp
  meshio/CanonicalCopy.cpp
  meshio/DirectBuild.cpp
  meshio/formats/TextScan.cpp
  meshio/formats/ArrayFaceCounts.cpp
  meshio/formats/ObjValidator.cpp
  meshio/formats/OffValidator.cpp
  meshio/formats/PlyHeader.cpp
  meshio/formats/PlyValueReader.cpp
  meshio/formats/PlyValidator.cpp
  meshio/formats/PlyCommonLayout.cpp
  meshio/formats/StlValidator.cpp
  meshio/formats/OmValidator.cpp
  meshio/formats/OmTopologyCheck.cpp
  meshio/formats/VtkMessageCapture.cpp
  meshio/formats/VtkLegacyReader.cpp
  meshio/formats/VtkPrecheck.cpp
  meshio/formats/VtkSurface.cpp
  meshio/formats/VtkValidator.cpp
  meshio/FieldTransfer.cpp
  compute/ComputedFields.cpp
  compute/Curvature.cpp
  compute/DistanceField.cpp
  scene/Scene.cpp
  scene/MeshBuild.cpp
  scene/SceneColoring.cpp
  scene/GeometryEdit.cpp
  batch/EventLog.cpp
  batch/StateDump.cpp
  paraview/ParaViewExport.cpp
)
target_link_libraries(quatview_data PUBLIC quatview_session quatview_fields quatview_math quatview_fileio
  OpenMeshCore VTK::CommonCore VTK::CommonDataModel nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE VTK::IOLegacy VTK::IOXML VTK::FiltersGeometry VTK::CommonMisc)
quatview_target_options(quatview_data)

# The pvbatch script is a Python file of its own (tools can read and check
# it); the build embeds its text for exportParaViewScript.
set(render_session_py ${CMAKE_CURRENT_SOURCE_DIR}/paraview/render_session.py)
set(render_session_h ${CMAKE_CURRENT_BINARY_DIR}/generated/paraview/RenderSessionScript.h)
add_custom_command(OUTPUT ${render_session_h}
  COMMAND ${CMAKE_COMMAND} -DIN=${render_session_py} -DOUT=${render_session_h}
          -DNAME=kRenderSessionScript -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${render_session_py} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding paraview/render_session.py")
target_sources(quatview_data PRIVATE ${render_session_h})
target_include_directories(quatview_data PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
