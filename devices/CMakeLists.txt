# handson::devices — hand trackers in, as HandFrames: the Leap Motion service (WebSocket), OpenXR,
# recordings (HandsOn's own, Leap v6 .jsonl, leapjs-playback .json.lz), playback, the desktop
# hand, the built-in demo motion, USB discovery. Qt, libusb and OpenXR stay out of its headers.
add_library(handson_devices
  src/DemoMotion.cpp
  src/DesktopHand.cpp
  src/FrameSource.cpp
  src/HandObjectRecording.cpp
  src/LeapJson.cpp
  src/LeapServiceTracker.cpp
  src/LeapPlayback.cpp
  src/LeapRecording.cpp
  src/LzString.cpp
  src/OpenXrTracker.cpp
  src/PlaybackTracker.cpp
  src/Recording.cpp
  src/Replay.cpp
  src/Sources.cpp
  src/Tracker.cpp
  src/UsbDiscovery.cpp
)
add_library(handson::devices ALIAS handson_devices)
target_include_directories(handson_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(handson_devices
  PUBLIC handson::core
  PRIVATE nlohmann_json::nlohmann_json Qt5::Core Qt5::Network Qt5::WebSockets
          PkgConfig::LIBUSB PkgConfig::OPENXR)
handson_target_defaults(handson_devices)
# OpenXR structs are initialised the way its spec shows, `XrFoo foo{XR_TYPE_FOO};`
set_source_files_properties(src/OpenXrTracker.cpp PROPERTIES
  COMPILE_OPTIONS -Wno-missing-field-initializers)
