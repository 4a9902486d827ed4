# handson_display: an X display for VTK where there is none (Xvfb), for offscreen rendering
add_library(handson_display display/src/Display.cpp)
add_library(handson::display ALIAS handson_display)
target_include_directories(handson_display PUBLIC display/include)
target_link_libraries(handson_display PRIVATE Qt5::Core)
handson_target_defaults(handson_display)

# handson_records: trainee records (Qt SQL: SQLite or PostgreSQL), export and the experiment
add_library(handson_records
  records/src/Charts.cpp
  records/src/Database.cpp
  records/src/Experiment.cpp
  records/src/Export.cpp
  records/src/Password.cpp
  records/src/Records.cpp
  records/src/Report.cpp
  records/src/Schema.cpp
  records/src/TrialData.cpp
)
add_library(handson::records ALIAS handson_records)
target_include_directories(handson_records PUBLIC records/include)
target_link_libraries(handson_records
  PUBLIC handson::scenes handson::devices
  PRIVATE handson::display nlohmann_json::nlohmann_json Qt5::Core Qt5::Network Qt5::Sql
          VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
          VTK::RenderingFreeType VTK::IOImage VTK::InteractionStyle)
# VTK's object factories (OpenGL, FreeType) register only where this runs over the sources
vtk_module_autoinit(TARGETS handson_records MODULES VTK::RenderingContextOpenGL2
                    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
target_compile_definitions(handson_records PRIVATE HANDSON_VERSION="${PROJECT_VERSION}")
handson_target_defaults(handson_records)

# handson_view: the 3-D view of a scene (VTK), for the GUI and handson-cli render
add_library(handson_view view/src/RenderScene.cpp view/src/SceneView.cpp)
add_library(handson::view ALIAS handson_view)
target_include_directories(handson_view PUBLIC view/include)
target_link_libraries(handson_view
  PUBLIC handson::scenes
  PRIVATE VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::FiltersCore
          VTK::FiltersSources VTK::IOImage VTK::InteractionStyle)
vtk_module_autoinit(TARGETS handson_view MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::InteractionStyle)
handson_target_defaults(handson_view)

# handson-cli: the command-line tool. (The Qt + VTK GUI: a later issue.)
add_executable(handson-cli
  cli/main.cpp
  cli/DevicesCommand.cpp
  cli/RecordCommand.cpp
  cli/RecordsCommands.cpp
  cli/RenderCommand.cpp
  cli/ReplayCommand.cpp
  cli/RunCommand.cpp
  cli/ValidateCommand.cpp
)
target_link_libraries(handson-cli PRIVATE handson::devices handson::scenes handson::records
                      handson::view handson::display
                      nlohmann_json::nlohmann_json Qt5::Core)
handson_target_defaults(handson-cli)
install(TARGETS handson-cli RUNTIME DESTINATION bin)
