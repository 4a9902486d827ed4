# handson-cli: the command-line tool. (The Qt + VTK GUI and the records database: later issues.)
add_executable(handson-cli
  cli/main.cpp
  cli/DevicesCommand.cpp
  cli/RecordCommand.cpp
  cli/ReplayCommand.cpp
  cli/RunCommand.cpp
  cli/ValidateCommand.cpp
)
target_link_libraries(handson-cli PRIVATE handson::devices handson::scenes nlohmann_json::nlohmann_json Qt5::Core)
handson_target_defaults(handson-cli)
install(TARGETS handson-cli RUNTIME DESTINATION bin)
