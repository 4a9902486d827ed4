# handson::scenes — scene and task files, the procedural part library, CAD import, the built-in
# scenes. Depends on core; no Qt, no VTK.
add_library(handson_scenes
  src/Json.cpp
  src/PartLibrary.cpp
  src/Scene.cpp
)
add_library(handson::scenes ALIAS handson_scenes)
target_include_directories(handson_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(handson_scenes PUBLIC handson::core)
handson_target_defaults(handson_scenes)
