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
  PRIVATE nlohmann_json::nlohmann_json Qt5::Core Qt5::Network Qt5::Sql
          VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
          VTK::RenderingFreeType VTK::IOImage VTK::InteractionStyle)
# VTK's object factories (OpenGL, FreeType) register only where this runs over the sources
vtk_module_autoinit(TARGETS handson_records MODULES VTK::RenderingContextOpenGL2
                    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
target_compile_definitions(handson_records PRIVATE HANDSON_VERSION="${PROJECT_VERSION}")
handson_target_defaults(handson_records)

# handson-cli: the command-line tool. (The Qt + VTK GUI: a later issue.)
add_executable(handson-cli
  cli/main.cpp
  cli/DevicesCommand.cpp
  cli/RecordCommand.cpp
  cli/RecordsCommands.cpp
  cli/ReplayCommand.cpp
  cli/RunCommand.cpp
  cli/ValidateCommand.cpp
)
target_link_libraries(handson-cli PRIVATE handson::devices handson::scenes handson::records
                      nlohmann_json::nlohmann_json Qt5::Core)
handson_target_defaults(handson-cli)
install(TARGETS handson-cli RUNTIME DESTINATION bin)
