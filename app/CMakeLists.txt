# handson_display: an X display for VTK where there is none (Xvfb), for offscreen rendering
add_library(handson_display display/src/Display.cpp)
add_library(handson::display ALIAS handson_display)
target_include_directories(handson_display PUBLIC display/include)
target_link_libraries(handson_display PRIVATE Qt5::Core)
handson_target_defaults(handson_display)

# handson_trial: one trial frame by frame (TrialRun), for the CLI, the experiment, the GUI and the
# benchmarks
add_library(handson_trial trial/src/TrialRun.cpp trial/src/TrialKeyframes.cpp trial/src/Trainee.cpp)
add_library(handson::trial ALIAS handson_trial)
target_include_directories(handson_trial PUBLIC trial/include)
target_link_libraries(handson_trial PUBLIC handson::scenes)
handson_target_defaults(handson_trial)
# handson_grasplab: the grasp matrix (shape families x sizes x masses x grasp types x speeds x
# dropouts, every method), for handson-cli grasp-matrix, the grasp benchmark and the tests
add_library(handson_grasplab grasplab/src/GraspMatrix.cpp grasplab/src/Specimens.cpp)
add_library(handson::grasplab ALIAS handson_grasplab)
target_include_directories(handson_grasplab PUBLIC grasplab/include)
target_link_libraries(handson_grasplab PUBLIC handson::core PRIVATE nlohmann_json::nlohmann_json
                      Threads::Threads)
handson_target_defaults(handson_grasplab)
# handson_graspreplay: real recorded human grasps (hand-object recordings) played through the
# virtual hand and scored, for handson-cli grasp-replay, its benchmark and the tests
add_library(handson_graspreplay graspreplay/src/GraspReplay.cpp)
add_library(handson::graspreplay ALIAS handson_graspreplay)
target_include_directories(handson_graspreplay PUBLIC graspreplay/include)
target_link_libraries(handson_graspreplay PUBLIC handson::core handson::devices handson::scenes
                      PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
handson_target_defaults(handson_graspreplay)
# handson_snapshot: a VTK render window's pixels into a PNG (the scene view's and the charts')
add_library(handson_snapshot snapshot/src/WindowPng.cpp)
add_library(handson::snapshot ALIAS handson_snapshot)
target_include_directories(handson_snapshot PUBLIC snapshot/include)
target_link_libraries(handson_snapshot PRIVATE VTK::RenderingCore VTK::IOImage)
handson_target_defaults(handson_snapshot)
# handson_records: trainee records (Qt SQL: SQLite or PostgreSQL), export, accounts and the
# experiment. No VTK, no X server.
add_library(handson_records
  records/src/Database.cpp
  records/src/Experiment.cpp
  records/src/Export.cpp
  records/src/Password.cpp
  records/src/Records.cpp
  records/src/Schema.cpp
  records/src/TrialData.cpp
)
add_library(handson::records ALIAS handson_records)
target_include_directories(handson_records PUBLIC records/include)
target_link_libraries(handson_records
  PUBLIC handson::trial handson::scenes handson::devices
  PRIVATE nlohmann_json::nlohmann_json Qt5::Core Qt5::Network Qt5::Sql)
target_compile_definitions(handson_records PRIVATE HANDSON_VERSION="${PROJECT_VERSION}")
handson_target_defaults(handson_records)
# handson_report: the experiment's report (HTML, summary.json, CSV) and its charts (VTK)
add_library(handson_report report/src/Charts.cpp report/src/Figure5.cpp report/src/Report.cpp)
add_library(handson::report ALIAS handson_report)
target_include_directories(handson_report PUBLIC report/include)
target_link_libraries(handson_report
  PUBLIC handson::records
  PRIVATE handson::display handson::snapshot nlohmann_json::nlohmann_json Qt5::Core
          VTK::ChartsCore VTK::ViewsContext2D VTK::RenderingContextOpenGL2 VTK::RenderingOpenGL2
          VTK::RenderingFreeType VTK::InteractionStyle)
# VTK's object factories (OpenGL, FreeType) register only where this runs over the sources
vtk_module_autoinit(TARGETS handson_report MODULES VTK::RenderingContextOpenGL2
                    VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
handson_target_defaults(handson_report)

# handson_xapi: learning records for an LRS (xAPI statements, their offline queue, HTTP(S) with
# libcurl). No VTK, no X server.
add_library(handson_xapi xapi/src/Statements.cpp xapi/src/Lrs.cpp)
add_library(handson::xapi ALIAS handson_xapi)
target_include_directories(handson_xapi PUBLIC xapi/include)
target_link_libraries(handson_xapi
  PUBLIC handson::records handson::scenes nlohmann_json::nlohmann_json
  PRIVATE CURL::libcurl Qt5::Core Qt5::Sql)
handson_target_defaults(handson_xapi)

# handson_view: the 3-D view of a scene (VTK), for the GUI and handson-cli render
add_library(handson_view view/src/RenderScene.cpp view/src/SceneView.cpp)
add_library(handson::view ALIAS handson_view)
target_include_directories(handson_view PUBLIC view/include)
target_link_libraries(handson_view
  PUBLIC handson::scenes
  PRIVATE handson::trial handson::snapshot VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
          VTK::FiltersCore VTK::FiltersSources VTK::InteractionStyle)
vtk_module_autoinit(TARGETS handson_view MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
                    VTK::InteractionStyle)
handson_target_defaults(handson_view)

# handson-cli: the command-line tool
add_executable(handson-cli
  cli/main.cpp
  cli/DevicesCommand.cpp
  cli/RecordCommand.cpp
  cli/RecordsCommands.cpp
  cli/RenderCommand.cpp
  cli/ReplayCommand.cpp
  cli/RunCommand.cpp
  cli/ValidateCommand.cpp
  cli/GraspMatrixCommand.cpp
  cli/GraspReplayCommand.cpp
  cli/ImportCommand.cpp
  cli/XapiCommand.cpp
)
target_link_libraries(handson-cli PRIVATE handson::devices handson::scenes handson::records
                      handson::grasplab handson::graspreplay handson::xapi
                      handson::report handson::view handson::display
                      nlohmann_json::nlohmann_json Qt5::Core)
handson_target_defaults(handson-cli)
install(TARGETS handson-cli RUNTIME DESTINATION bin)

# handson: the trainer workstation (Qt Widgets + VTK), English and Simplified Chinese
set(CMAKE_AUTOMOC ON)
qt5_add_translation(HANDSON_QM gui/translations/handson_zh_CN.ts)
set(HANDSON_I18N_QRC ${CMAKE_CURRENT_BINARY_DIR}/handson_i18n.qrc)
file(WRITE ${HANDSON_I18N_QRC}
     "<RCC><qresource prefix=\"/i18n\"><file alias=\"handson_zh_CN.qm\">${CMAKE_CURRENT_BINARY_DIR}/handson_zh_CN.qm</file></qresource></RCC>\n")
set_source_files_properties(${HANDSON_I18N_QRC} PROPERTIES OBJECT_DEPENDS "${HANDSON_QM}")
qt5_add_resources(HANDSON_I18N_SRC ${HANDSON_I18N_QRC})
add_library(handson_gui STATIC
  gui/AppSettings.cpp
  gui/Dialogs.cpp
  gui/LearningRecords.cpp
  gui/LivePanel.cpp
  gui/MainMenus.cpp
  gui/MainWindow.cpp
  gui/MessageBar.cpp
  gui/RecordsDesk.cpp
  gui/RecordsSession.cpp
  gui/SecretStore.cpp
  gui/ReplayPanel.cpp
  gui/ResultsPanel.cpp
  gui/SceneLoader.cpp
  gui/TaskPanel.cpp
  gui/TrialController.cpp
  gui/TrialPanel.cpp
  gui/Viewport.cpp
  ${HANDSON_I18N_SRC}
)
add_library(handson::gui ALIAS handson_gui)
target_include_directories(handson_gui PUBLIC gui)
target_link_libraries(handson_gui
  PUBLIC handson::records handson::report handson::view handson::devices handson::xapi
         handson::graspreplay Qt5::Widgets
  PRIVATE handson::display Qt5::Concurrent Qt5Keychain::Qt5Keychain VTK::GUISupportQt
          VTK::RenderingOpenGL2 VTK::CommonCore)
vtk_module_autoinit(TARGETS handson_gui MODULES VTK::RenderingOpenGL2 VTK::GUISupportQt)
handson_target_defaults(handson_gui)
add_executable(handson gui/main.cpp)
target_link_libraries(handson PRIVATE handson::gui VTK::GUISupportQt)
vtk_module_autoinit(TARGETS handson MODULES VTK::RenderingOpenGL2 VTK::GUISupportQt)
handson_target_defaults(handson)
add_dependencies(handson handson-cli)
install(TARGETS handson RUNTIME DESTINATION bin)

