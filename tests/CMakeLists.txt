include(GoogleTest)

# sanitized builds run the simulation several times slower (measured: twenty synthetic trainees
# on the A320 engine take over 600 s under ASan, 40 s optimised)
if(HANDSON_SANITIZE)
  set(HANDSON_TEST_TIMEOUT 2400)
  # third-party code loaded at run time leaks at exit, in modules LeakSanitizer cannot name once
  # they are unloaded ("<unknown module>"): Mesa's llvmpipe driver in every program that renders
  # (112 bytes), the OpenXR loader and Monado in every OpenXR session (about 3 kB, allocated
  # inside xrCreateInstance; HandsOn destroys its instance). Those tests run without leak
  # detection; address and undefined-behaviour errors still abort them. Qt's own per-function
  # watchdog (5 min) is lengthened with the rest.
  set(HANDSON_THIRD_PARTY_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
else()
  set(HANDSON_TEST_TIMEOUT 600)
endif()

# handson_add_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, its cases in CTest.
function(handson_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    HANDSON_LEAP_RECORDINGS_DIR="${HANDSON_LEAP_RECORDINGS_DIR}")
  handson_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${HANDSON_TEST_TIMEOUT})
endfunction()

handson_add_test(core_tests
  SOURCES
    core/ContactWrenchTest.cpp
    core/EffectorsTest.cpp
    core/FasteningTest.cpp
    core/FingerStopTest.cpp
    core/FrameGateTest.cpp
    core/GraspTestTest.cpp
    core/HandPoserTest.cpp
    core/HandScriptTest.cpp
    core/HandSimulatorTest.cpp
    core/LeapFrameTest.cpp
    core/OpenXrHandTest.cpp
    core/PartShapeTest.cpp
    core/PhysicsWorldTest.cpp
    core/PrintableTextTest.cpp
    core/RestTest.cpp
    core/SkeletonTest.cpp
    core/SkinMeshTest.cpp
    core/SkinParticlesTest.cpp
    core/SkinningTest.cpp
    core/SurfaceIndexTest.cpp
    core/TaskRunnerTest.cpp
    core/TimestampGuardTest.cpp
  LIBS handson::core)

handson_add_test(devices_tests
  SOURCES
    devices/DemoMotionTest.cpp
    devices/DesktopHandTest.cpp
    devices/LeapJsonTest.cpp
    devices/LeapRecordingTest.cpp
    devices/OpenXrTrackerTest.cpp
    devices/PlaybackTrackerTest.cpp
    devices/RealRecordingsTest.cpp
    devices/RecordingFormatsTest.cpp
    devices/UsbDiscoveryTest.cpp
  LIBS handson::devices nlohmann_json::nlohmann_json)

handson_add_test(graspreplay_tests
  SOURCES graspreplay/GraspReplayTest.cpp
  LIBS handson::graspreplay)
target_compile_definitions(graspreplay_tests PRIVATE
  HANDSON_REAL_GRASPS_DIR="${PROJECT_SOURCE_DIR}/../shared/real-grasps")
handson_add_test(grasplab_tests
  SOURCES grasplab/GraspMatrixTest.cpp
  LIBS handson::grasplab)

handson_add_test(app_tests
  SOURCES app/CliTest.cpp
  LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(app_tests PRIVATE HANDSON_CLI="$<TARGET_FILE:handson-cli>"
                                            HANDSON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(app_tests handson-cli)

# the layers stay apart, and the translation is complete (cmake/LayerCheck.cmake)
add_test(NAME layer_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DTS_FILE=${PROJECT_SOURCE_DIR}/app/gui/translations/handson_zh_CN.ts
                 -P ${PROJECT_SOURCE_DIR}/cmake/LayerCheck.cmake)

# the code follows .clang-format
find_program(HANDSON_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(HANDSON_CLANG_FORMAT)
  add_test(NAME format_check
           COMMAND ${CMAKE_COMMAND} -DCLANG_FORMAT=${HANDSON_CLANG_FORMAT}
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/FormatCheck.cmake)
endif()

handson_add_test(simulation_tests
  SOURCES
    core/SimulationTest.cpp
  LIBS handson::devices)

# a real OpenXR runtime: Monado, built once from ../shared/openxr-runtime into the build tree
# (about 70 s; its Debian packages come from scripts/setup-debian.sh), in-process, headless,
# driven over its remote driver's socket by the tests
set(HANDSON_OPENXR_RUNTIME_DIR "${PROJECT_SOURCE_DIR}/../shared/openxr-runtime"
    CACHE PATH "Monado's source archive and build script (../shared/openxr-runtime)")
set(HANDSON_MONADO_DIR "${CMAKE_BINARY_DIR}/monado")
set(HANDSON_MONADO_MANIFEST "${HANDSON_MONADO_DIR}/openxr_monado-dev.json")
if(EXISTS "${HANDSON_OPENXR_RUNTIME_DIR}/build-monado.sh")
  file(GLOB HANDSON_MONADO_ARCHIVE "${HANDSON_OPENXR_RUNTIME_DIR}/monado-*.tar.gz")
  add_custom_command(OUTPUT "${HANDSON_MONADO_MANIFEST}"
    COMMAND sh "${HANDSON_OPENXR_RUNTIME_DIR}/build-monado.sh" "${HANDSON_MONADO_DIR}"
    DEPENDS "${HANDSON_OPENXR_RUNTIME_DIR}/build-monado.sh" ${HANDSON_MONADO_ARCHIVE}
    COMMENT "Building Monado, the OpenXR runtime the tests run against"
    USES_TERMINAL VERBATIM)
  add_custom_target(monado_runtime ALL DEPENDS "${HANDSON_MONADO_MANIFEST}")
else()
  message(WARNING "no ${HANDSON_OPENXR_RUNTIME_DIR}/build-monado.sh: the OpenXR runtime tests "
                  "will fail saying so")
  add_custom_target(monado_runtime)
endif()
add_executable(openxr_runtime_tests support/QtTestMain.cpp devices/OpenXrRuntimeTest.cpp)
target_link_libraries(openxr_runtime_tests PRIVATE handson::trial handson::devices Qt5::Core
                      GTest::gtest)
target_compile_definitions(openxr_runtime_tests PRIVATE
  MONADO_MANIFEST="${HANDSON_MONADO_MANIFEST}" HANDSON_CLI="$<TARGET_FILE:handson-cli>")
add_dependencies(openxr_runtime_tests handson-cli monado_runtime)
handson_target_defaults(openxr_runtime_tests)
# one process per test (each sets the runtime's environment), never two at once: each test
# has a port of its own, but Monado's in-process runtime uses the machine's Vulkan software
# device, and two of them at once only slow each other down
if(HANDSON_SANITIZE)
  gtest_discover_tests(openxr_runtime_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
                       ENVIRONMENT "${HANDSON_THIRD_PARTY_TEST_ENV}")
else()
  gtest_discover_tests(openxr_runtime_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
endif()

# trackers that need a Qt event loop: one QCoreApplication for the process
add_executable(tracker_tests
  support/QtTestMain.cpp
  devices/LeapServiceTrackerTest.cpp
  devices/TrackerTest.cpp
)
target_link_libraries(tracker_tests PRIVATE handson::devices nlohmann_json::nlohmann_json
                      Qt5::Core Qt5::Network Qt5::WebSockets GTest::gtest)
target_compile_definitions(tracker_tests PRIVATE
  HANDSON_LEAP_RECORDINGS_DIR="${HANDSON_LEAP_RECORDINGS_DIR}"
  HANDSON_CLI="$<TARGET_FILE:handson-cli>")
add_dependencies(tracker_tests handson-cli)
handson_target_defaults(tracker_tests)
gtest_discover_tests(tracker_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

handson_add_test(scenes_tests
  SOURCES
    scenes/CadImportTest.cpp
    scenes/MeshImportTest.cpp
    scenes/PartLibraryTest.cpp
    scenes/SceneFileTest.cpp
    scenes/TaskScriptTest.cpp
  LIBS handson::scenes handson::devices)  # the tests read recordings; scenes never link devices
target_compile_definitions(scenes_tests PRIVATE
  HANDSON_CAD_DIR="${PROJECT_SOURCE_DIR}/../shared/cad")

handson_add_test(builtin_scenes_tests
  SOURCES scenes/BuiltInScenesTest.cpp scenes/CrowdTest.cpp scenes/TraineeTest.cpp
    scenes/FasteningTrialTest.cpp scenes/EverydayPartsTest.cpp
  LIBS handson::trial)
# (tests/scenes/untuned: a scene and script written after the trainee's motor models)
target_compile_definitions(builtin_scenes_tests PRIVATE HANDSON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# seeks from keyframes, bit for bit against the trial played straight
handson_add_test(seek_tests
  SOURCES scenes/KeyframeSeekTest.cpp
  LIBS handson::trial handson::devices)

# pinned hashes of whole trials (the constants hold for the optimised build)
handson_add_test(trial_hash_tests
  SOURCES scenes/TrialHashTest.cpp
  LIBS handson::trial handson::devices)
if(HANDSON_SANITIZE)
  target_compile_definitions(trial_hash_tests PRIVATE HANDSON_SANITIZED=1)
else()
  target_compile_definitions(trial_hash_tests PRIVATE HANDSON_SANITIZED=0)
endif()

# the records: every suite against a real SQLite file and a real PostgreSQL server that the
# tests start themselves (tests/support/PostgresServer.h)
function(handson_add_records_test name)
  add_executable(${name} records/RecordsTestMain.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE handson::records nlohmann_json::nlohmann_json
                        Qt5::Core Qt5::Sql Qt5::Gui GTest::gtest)
  target_compile_definitions(${name} PRIVATE HANDSON_CLI="$<TARGET_FILE:handson-cli>"
                             HANDSON_LEAP_RECORDINGS_DIR="${HANDSON_LEAP_RECORDINGS_DIR}")
  handson_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${HANDSON_TEST_TIMEOUT})
endfunction()
handson_add_records_test(records_tests records/RecordsTest.cpp)
add_executable(records_writer records/RecordsWriter.cpp)
target_link_libraries(records_writer PRIVATE handson::records Qt5::Core)
handson_target_defaults(records_writer)
handson_add_records_test(records_durability_tests records/DurabilityTest.cpp)
target_compile_definitions(records_durability_tests PRIVATE
                           RECORDS_WRITER="$<TARGET_FILE:records_writer>")
add_dependencies(records_durability_tests records_writer)
handson_add_records_test(records_export_tests records/ExportTest.cpp)
handson_add_records_test(records_experiment_tests records/ExperimentTest.cpp)
target_link_libraries(records_experiment_tests PRIVATE handson::report)
add_dependencies(records_experiment_tests handson-cli)
# the shards as a Slurm job array on a single-node Slurm the test starts (issue 37)
handson_add_records_test(records_slurm_tests records/SlurmTest.cpp)
target_compile_definitions(records_slurm_tests PRIVATE HANDSON_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(records_slurm_tests handson-cli)

# learning records: xAPI statements, and a real LRS (tests/lrs, installed by the setup script)
handson_add_records_test(xapi_tests xapi/XapiTest.cpp)
target_link_libraries(xapi_tests PRIVATE handson::xapi)
target_compile_definitions(xapi_tests PRIVATE HANDSON_LRS_DIR="${CMAKE_SOURCE_DIR}/tests/lrs")
add_dependencies(xapi_tests handson-cli)

# the workstation: Qt Test with a real window (an Xvfb of its own when there is no display)
add_executable(gui_tests gui/GuiTest.cpp)
set_target_properties(gui_tests PROPERTIES AUTOMOC ON)
target_link_libraries(gui_tests PRIVATE handson::gui handson::display Qt5::Test VTK::GUISupportQt)
vtk_module_autoinit(TARGETS gui_tests MODULES VTK::RenderingOpenGL2 VTK::GUISupportQt)
target_compile_definitions(gui_tests PRIVATE HANDSON_GUI="$<TARGET_FILE:handson>"
                           HANDSON_REAL_GRASPS_DIR="${PROJECT_SOURCE_DIR}/../shared/real-grasps"
                           HANDSON_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
                           MONADO_MANIFEST="${HANDSON_MONADO_MANIFEST}")
add_dependencies(gui_tests handson monado_runtime)
handson_target_defaults(gui_tests)
add_test(NAME gui_tests COMMAND gui_tests)
# no D-Bus session: no keyring is asked (workstation_tests checks both ways)
set_tests_properties(gui_tests PROPERTIES TIMEOUT 900
                     ENVIRONMENT "DBUS_SESSION_BUS_ADDRESS=unix:path=/nonexistent/handson-no-bus")
if(HANDSON_SANITIZE)
  set_tests_properties(gui_tests PROPERTIES TIMEOUT ${HANDSON_TEST_TIMEOUT}
                       ENVIRONMENT "${HANDSON_THIRD_PARTY_TEST_ENV};QTEST_FUNCTION_TIMEOUT=2400000")
endif()

# the workstation kept open all day (issue 37): a hanging LRS, background exports, the secrets
# in the system keyring: once with GNOME Keyring running in a D-Bus session of the test's own,
# once with no keyring at all
add_executable(workstation_tests gui/WorkstationTest.cpp)
set_target_properties(workstation_tests PROPERTIES AUTOMOC ON)
target_link_libraries(workstation_tests PRIVATE handson::gui handson::display Qt5::Test
                      Qt5::Network VTK::GUISupportQt)
vtk_module_autoinit(TARGETS workstation_tests MODULES VTK::RenderingOpenGL2 VTK::GUISupportQt)
handson_target_defaults(workstation_tests)
find_program(HANDSON_DBUS_RUN_SESSION dbus-run-session REQUIRED)
add_test(NAME workstation_tests COMMAND workstation_tests)
set_tests_properties(workstation_tests PROPERTIES TIMEOUT 600
                     ENVIRONMENT "HANDSON_TEST_KEYRING=none;DBUS_SESSION_BUS_ADDRESS=unix:path=/nonexistent/handson-no-bus")
add_test(NAME workstation_keyring_tests
         COMMAND ${HANDSON_DBUS_RUN_SESSION} -- sh ${CMAKE_CURRENT_SOURCE_DIR}/gui/with-keyring.sh
                 $<TARGET_FILE:workstation_tests>)
set_tests_properties(workstation_keyring_tests PROPERTIES TIMEOUT 600)

# screenshot baselines of the scene view (tests/baselines), compared with a tolerance
add_executable(view_tests view/ScreenshotTest.cpp)
target_link_libraries(view_tests PRIVATE handson::view handson::display Qt5::Gui GTest::gtest)
target_compile_definitions(view_tests PRIVATE
  HANDSON_BASELINES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/baselines"
  HANDSON_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
handson_target_defaults(view_tests)
if(HANDSON_SANITIZE)
  gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${HANDSON_THIRD_PARTY_TEST_ENV}")
else()
  gtest_discover_tests(view_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
