# Google Benchmark suites. Run: build/default/bench/hand_bench --benchmark_out=hand.json
add_executable(hand_bench HandBenchmark.cpp)
target_link_libraries(hand_bench PRIVATE handson::devices benchmark::benchmark benchmark::benchmark_main)
handson_target_defaults(hand_bench)

# the whole step, and the per-particle Bullet baseline (which needs Bullet itself)
add_executable(step_bench StepBenchmark.cpp)
target_link_libraries(step_bench PRIVATE handson::devices PkgConfig::BULLET benchmark::benchmark
                                         benchmark::benchmark_main)
handson_target_defaults(step_bench)

# trackers: a Leap message parsed and mapped, a recording line, a .json.lz import
add_executable(devices_bench DevicesBenchmark.cpp)
target_link_libraries(devices_bench PRIVATE handson::devices benchmark::benchmark
                                            benchmark::benchmark_main)
target_compile_definitions(devices_bench PRIVATE
  HANDSON_LEAP_RECORDINGS_DIR="${HANDSON_LEAP_RECORDINGS_DIR}")
handson_target_defaults(devices_bench)

# scene files: parsing a JSON object of 10^3 .. 10^6 keys (the duplicate check linear)
add_executable(scene_file_bench SceneFileBenchmark.cpp)
target_link_libraries(scene_file_bench PRIVATE handson::scenes benchmark::benchmark
                                               benchmark::benchmark_main)
handson_target_defaults(scene_file_bench)

# the surface index's queries, the grid against the FLANN kd-tree it replaced (same samples,
# same queries, one run); FLANN is header-only and needs lz4 only
add_executable(surface_bench SurfaceIndexBenchmark.cpp)
target_link_libraries(surface_bench PRIVATE handson::core PkgConfig::LZ4 benchmark::benchmark
                                            benchmark::benchmark_main)
target_include_directories(surface_bench SYSTEM PRIVATE ${FLANN_INCLUDE_DIR})
handson_target_defaults(surface_bench)

# real scenes frame by frame: the built-in reference trials, generated benches of 30 to 300
# resting parts idle and with a hand at work, and Bullet alone on the same benches
add_executable(scene_bench SceneBenchmark.cpp)
target_link_libraries(scene_bench PRIVATE handson::trial benchmark::benchmark
                                          benchmark::benchmark_main)
handson_target_defaults(scene_bench)

# frames a second of each built-in scene with the hand moving, drawn offscreen (needs X: Xvfb)
add_executable(render_bench RenderBenchmark.cpp)
target_link_libraries(render_bench PRIVATE handson::view handson::trial handson::display Qt5::Core
                                           VTK::RenderingCore VTK::RenderingOpenGL2 VTK::FiltersSources
                                           benchmark::benchmark)
vtk_module_autoinit(TARGETS render_bench MODULES VTK::RenderingOpenGL2)
handson_target_defaults(render_bench)

# a smoke run with the tests: the suites still build and run (no timing is asserted)
if(HANDSON_BUILD_TESTS)
  add_test(NAME bench_smoke
           COMMAND hand_bench --benchmark_min_time=0.01 --benchmark_filter=OneHand|ParticlesOnly)
  add_test(NAME step_bench_smoke
           COMMAND step_bench --benchmark_min_time=0.01 --benchmark_filter=WholeStep/particles:1088/parts:10/)
  add_test(NAME devices_bench_smoke COMMAND devices_bench --benchmark_min_time=0.01)
  add_test(NAME scene_file_bench_smoke
           COMMAND scene_file_bench --benchmark_min_time=0.01 --benchmark_filter=/1000$)
  add_test(NAME surface_bench_smoke COMMAND surface_bench --benchmark_min_time=0.01)
  add_test(NAME scene_bench_smoke
           COMMAND scene_bench --benchmark_min_time=0.01
                   --benchmark_filter=ReferenceTrial/workbench|Bench/parts:30/hand:0|BulletOnly/parts:30)
  add_test(NAME seek_bench_smoke
           COMMAND seek_bench --benchmark_filter=trial:0/forward:0|Keyframe)
  add_test(NAME render_bench_smoke
           COMMAND render_bench --benchmark_min_time=0.01 --benchmark_filter=/workbench/real_time$)
endif()

# real recorded human grasps of mesh parts (../shared/real-grasps), whole sequences: the frame
# cost of a tracked hand closing on a real object, per grasp rule and for gesture binding
add_executable(grasp_bench GraspReplayBenchmark.cpp)
target_link_libraries(grasp_bench PRIVATE handson::graspreplay benchmark::benchmark
                                          benchmark::benchmark_main)
target_compile_definitions(grasp_bench PRIVATE
  HANDSON_REAL_GRASPS_DIR="${PROJECT_SOURCE_DIR}/../shared/real-grasps")
handson_target_defaults(grasp_bench)

# seeks in a stored trial from its keyframes (the window's seek bar): the longest built-in
# reference trial and a five-minute A320 trial, backward and forward
add_executable(seek_bench SeekBenchmark.cpp)
target_link_libraries(seek_bench PRIVATE handson::trial benchmark::benchmark
                                         benchmark::benchmark_main)
handson_target_defaults(seek_bench)
