# data: the math core, meshes and the OpenMesh -> VTK bridge.
# May use GLM, OpenMesh and VTK's data model; never Qt, never rendering.
find_package(nlohmann_json 3 REQUIRED)

add_library(quatview_data STATIC
  Transforms.cpp
  Quaternion.cpp
  TrackballMath.cpp
  ViewPreset.cpp
  EventLog.cpp
  ObjectMath.cpp
  ShearScale.cpp
  SessionFrames.cpp
  AtomicFile.cpp
  CameraJson.cpp
  StateDump.cpp
  Mesh.cpp
  Primitives.cpp
  MeshBridge.cpp
  MeshLoader.cpp
  MeshValidator.cpp
  ObjValidator.cpp
  OffValidator.cpp
  PlyHeader.cpp
  PlyValueReader.cpp
  PlyValidator.cpp
  StlValidator.cpp
  OmValidator.cpp
  OmTopologyCheck.cpp
  FaceList.cpp
  TextScan.cpp
  ScratchFile.cpp
  FileOutBuf.cpp
  TriangleMeshBuilder.cpp
  CanonicalTriangles.cpp
  PointIds.cpp
  MeshInfo.cpp
  MeshInfoJson.cpp
  MeshWriter.cpp
  MeshTransform.cpp
  Scene.cpp
  Session.cpp
  QuatInterp.cpp
  SessionInterpolation.cpp
  SessionJson.cpp
  ParaViewExport.cpp
)
target_include_directories(quatview_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(quatview_data PUBLIC glm::glm OpenMeshCore VTK::CommonCore VTK::CommonDataModel
  nlohmann_json::nlohmann_json Threads::Threads)
# OpenMesh's headers want _USE_MATH_DEFINES semantics on some platforms; GLM
# needs its experimental extensions for gtx headers.
target_compile_definitions(quatview_data PUBLIC GLM_ENABLE_EXPERIMENTAL)
quatview_target_options(quatview_data)
