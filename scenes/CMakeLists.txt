# handson::scenes — scene and task files, the procedural part library, CAD import, the built-in
# scenes. Depends on core only (never on devices); no Qt, no VTK.
add_library(handson_scenes
  src/CadImport.cpp
  src/CadScene.cpp
  src/ConvexDecomposition.cpp
  src/Json.cpp
  src/MeshImport.cpp
  src/PartLibrary.cpp
  src/Resources.cpp
  src/Scene.cpp
  src/SceneInstance.cpp
  src/TaskScriptCompile.cpp
  src/TaskScriptFormat.cpp
  src/TaskScriptStream.cpp
  src/TrialInput.cpp
)
add_library(handson::scenes ALIAS handson_scenes)
target_include_directories(handson_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(handson_scenes PUBLIC handson::core)
# PCL only where it is used (MeshImport.cpp), and only the components it needs
target_include_directories(handson_scenes SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(handson_scenes PRIVATE ${PCL_COMMON_LIBRARIES} ${PCL_IO_LIBRARIES}
                      ${PCL_FILTERS_LIBRARIES} ${PCL_FEATURES_LIBRARIES} ${PCL_SEARCH_LIBRARIES}
                      ${PCL_SURFACE_LIBRARIES} ${PCL_KDTREE_LIBRARIES})
target_compile_definitions(handson_scenes PRIVATE ${PCL_DEFINITIONS})
# Bullet's HACD (libbullet-extras-dev) decomposes non-convex meshes (ConvexDecomposition.cpp);
# it uses its own double-precision types, not btScalar
find_library(HACD_LIBRARY NAMES HACD REQUIRED)
find_path(HACD_INCLUDE_DIR HACD/hacdHACD.h PATH_SUFFIXES bullet REQUIRED)
target_include_directories(handson_scenes SYSTEM PRIVATE ${HACD_INCLUDE_DIR})
target_link_libraries(handson_scenes PRIVATE ${HACD_LIBRARY})
# OpenCASCADE for STEP and IGES (CadImport.cpp only; its headers stay out of every public
# header): the toolkits XCAF reading, meshing and volumes use, named one by one (7.6 names)
target_include_directories(handson_scenes SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(handson_scenes PRIVATE TKXDESTEP TKXDEIGES TKSTEP TKIGES TKXSBase TKXCAF
                      TKVCAF TKCAF TKLCAF TKMesh TKTopAlgo TKBRep TKG3d TKG2d TKGeomBase TKMath
                      TKernel)
handson_target_defaults(handson_scenes)
target_compile_definitions(handson_scenes PRIVATE
  HANDSON_SOURCE_RESOURCES="${PROJECT_SOURCE_DIR}/resources")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/ DESTINATION share/handson
        FILES_MATCHING PATTERN "*.json")
