# handson::core — the simulation: hand model, skinning, particles, frame mapping and checks,
# rigid parts, surface samples and contacts.
# Depends on Eigen and Bullet (private: its types never reach a public header).
# No Qt, no VTK, no I/O.
add_library(handson_core
  src/AssistedGrasp.cpp
  src/Contacts.cpp
  src/DropoutHold.cpp
  src/ControllerBinding.cpp
  src/Effectors.cpp
  src/Fastening.cpp
  src/FasteningPass.cpp
  src/FingerStop.cpp
  src/Follow.cpp
  src/FrameGate.cpp
  src/GestureBinding.cpp
  src/GraspTest.cpp
  src/ContactWrench.cpp
  src/HandDimensions.cpp
  src/HandFrame.cpp
  src/HandModel.cpp
  src/HandPoser.cpp
  src/HandScript.cpp
  src/HandSettings.cpp
  src/HandSimulator.cpp
  src/Hold.cpp
  src/Interaction.cpp
  src/LeapFrame.cpp
  src/Measures.cpp
  src/MountTransform.cpp
  src/JointHand.cpp
  src/OpenXrHand.cpp
  src/PartShape.cpp
  src/PartState.cpp
  src/PhysicsWorld.cpp
  src/PrintableText.cpp
  src/Simulation.cpp
  src/Skeleton.cpp
  src/SkinMeshGenerator.cpp
  src/SkinParticles.cpp
  src/Skinning.cpp
  src/SurfaceIndex.cpp
  src/TaskRunner.cpp
  src/TimestampGuard.cpp
)
add_library(handson::core ALIAS handson_core)
target_include_directories(handson_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(handson_core PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET)
target_compile_features(handson_core PUBLIC cxx_std_17)
handson_target_defaults(handson_core)
