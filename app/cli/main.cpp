#include <handson/records/TrialData.h>

#include <QCoreApplication>

#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "Commands.h"

namespace {

constexpr const char* kUsage =
    "usage: handson-cli <command> [options]\n"
    "\n"
    "HandsOn: assembly training with a physics-based virtual hand.\n"
    "\n"
    "commands:\n"
    "  replay    drive the virtual hands through a recording (or the built-in demo motion)\n"
    "            and report frames, rejections, particle offsets and frame time\n"
    "  devices   list the trackers found on USB and whether each source can be used\n"
    "  record    record a live source (Leap Motion, OpenXR, the desktop hand) to a file\n"
    "  validate  check scene and task files, naming the line and field of any mistake\n"
    "  scenes    list the built-in scenes and their tasks\n"
    "  run       run one trial of a task headless, from a hand script or a recording\n"
    "  experiment  the comparison of methods with synthetic trainees, into the records, with\n"
    "            a report (HTML, charts, summary)\n"
    "  merge     copy the records of experiment shards (or any databases) into one\n"
    "  export    export the records (CSV or JSON, pseudonymised if asked): trainers only\n"
    "  trainer   add a trainer account to the records\n"
    "  import    a STEP or IGES assembly (OpenCASCADE) into a scene file and meshes to edit\n"
    "  render    draw a scene (its task's targets, the hand, overlays) offscreen into a PNG\n"
    "  grasp-matrix  what the hand holds: shape families x sizes x masses x grasp types x\n"
    "            carry speeds x dropouts, for every method (docs/grasp-matrix.md)\n"
    "  grasp-replay  real recorded human grasps (hand joints, object mesh and pose) played\n"
    "            through the virtual hand with each method, scored (docs/real-grasps.md)\n"
    "  xapi      the trials as xAPI statements: preview them, send them to a learning record\n"
    "            store (LRS), and see its offline queue (docs/xapi.md)\n"
    "\n"
    "Run 'handson-cli <command> --help' for a command's options.\n";

}  // namespace

int main(int argc, char** argv) {
    // Qt SQL's drivers and the Leap client need an application object, before anything else
    QCoreApplication app(argc, argv);
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::fputs(kUsage, stderr);
        return handson::cli::kExitUsage;
    }
    const std::string command = args.front();
    args.erase(args.begin());
    try {
        if (command == "--help" || command == "-h" || command == "help") {
            std::fputs(kUsage, stdout);
            return handson::cli::kExitOk;
        }
        if (command == "--version") {
            std::printf("handson-cli %s\n", handson::records::appVersion().c_str());
            return handson::cli::kExitOk;
        }
        if (command == "replay") return handson::cli::replayCommand(args);
        if (command == "devices") return handson::cli::devicesCommand(args);
        if (command == "record") return handson::cli::recordCommand(args);
        if (command == "validate") return handson::cli::validateCommand(args);
        if (command == "scenes") return handson::cli::scenesCommand(args);
        if (command == "run") return handson::cli::runCommand(args);
        if (command == "experiment") return handson::cli::experimentCommand(args);
        if (command == "merge") return handson::cli::mergeCommand(args);
        if (command == "export") return handson::cli::exportCommand(args);
        if (command == "trainer") return handson::cli::trainerCommand(args);
        if (command == "render") return handson::cli::renderCommand(args);
        if (command == "grasp-matrix") return handson::cli::graspMatrixCommand(args);
        if (command == "grasp-replay") return handson::cli::graspReplayCommand(args);
        if (command == "xapi") return handson::cli::xapiCommand(args);
        if (command == "import") return handson::cli::importCommand(args);
        std::fprintf(stderr, "handson-cli: unknown command '%s'\n\n%s", command.c_str(), kUsage);
        return handson::cli::kExitUsage;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "handson-cli %s: %s\n", command.c_str(), e.what());
        return handson::cli::kExitInputError;
    }
}
