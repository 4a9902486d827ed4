cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config (the GUI, the view, the report) needs MPI::MPI_C.
project(HandsOn VERSION 0.1.0 DESCRIPTION "Assembly training with a physics-based virtual hand"
        LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# Tests and benchmarks only when HandsOn is the top-level project.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(HANDSON_TOP_LEVEL ON)
else()
  set(HANDSON_TOP_LEVEL OFF)
endif()
option(HANDSON_BUILD_TESTS "Build the GoogleTest suites" ${HANDSON_TOP_LEVEL})
option(HANDSON_BUILD_BENCHMARKS "Build the Google Benchmark suites" ${HANDSON_TOP_LEVEL})
option(HANDSON_WARNINGS_AS_ERRORS "Treat warnings in HandsOn's own code as errors" OFF)
option(HANDSON_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
set(HANDSON_LEAP_RECORDINGS_DIR "${PROJECT_SOURCE_DIR}/../shared/leap-recordings"
    CACHE PATH "Folder with the real Leap Motion recordings the tests read")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(HandsOnWarnings)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(CURL 7.85 REQUIRED)  # the LRS's HTTP(S) (app/xapi)
# Bullet in double precision: parts are millimetres small and the world is in metres
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
# FLANN's kd-tree is header-only; lz4 is what its headers call (not its hdf5-pulling .pc file)
find_path(FLANN_INCLUDE_DIR flann/flann.hpp REQUIRED)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
# devices: the Leap service's WebSocket (Qt 5, as Debian's VTK uses), USB discovery, OpenXR
find_package(Qt5 5.15 REQUIRED COMPONENTS Core Network WebSockets)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(OPENXR REQUIRED IMPORTED_TARGET openxr)
# scenes: CAD and scan import
find_package(PCL 1.13 REQUIRED COMPONENTS common io filters features search surface kdtree)
# scenes: STEP and IGES assemblies (OpenCASCADE 7.6's XCAF; each toolkit linked by name)
find_package(OpenCASCADE REQUIRED)
if(OpenCASCADE_VERSION VERSION_LESS 7.6)
  message(FATAL_ERROR "OpenCASCADE 7.6 or later is needed (found ${OpenCASCADE_VERSION})")
endif()
# app/records: trainee records through Qt SQL (SQLite and PostgreSQL drivers are plugins)
find_package(Qt5 5.15 REQUIRED COMPONENTS Sql Widgets Concurrent Test LinguistTools)
# the workstation's secrets in the system keyring (Debian: qtkeychain-qt5-dev)
find_package(Qt5Keychain REQUIRED)
# the experiment report's charts and the scene view (VTK's headers stay in their .cpp files)
find_package(VTK 9.1 REQUIRED COMPONENTS ChartsCore ViewsContext2D RenderingContextOpenGL2
             RenderingOpenGL2 RenderingFreeType IOImage InteractionStyle FiltersCore
             FiltersSources GUISupportQt)

add_subdirectory(core)
add_subdirectory(devices)
add_subdirectory(scenes)
add_subdirectory(app)

if(HANDSON_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(HANDSON_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
