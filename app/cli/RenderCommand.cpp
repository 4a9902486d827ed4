// handson-cli render: the GUI's scene view drawn offscreen into a PNG.

#include <handson/display/Display.h>
#include <handson/trial/TrialRun.h>
#include <handson/view/RenderScene.h>

#include <cstdio>
#include <cstdlib>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kRenderUsage =
    "usage: handson-cli render --scene NAME|FILE --out FILE.png [--task ID] [--overlays LIST]\n"
    "                          [--camera trainee|overview|closeup] [--at SECONDS|grasp]\n"
    "                          [--method ours|physics|gesture|controller] [--size WxH]\n"
    "\n"
    "Draws the scene view of the GUI offscreen into a PNG (default 1280x720). With --task, the\n"
    "task's targets are shown as ghosts and its reference hand script is played up to --at:\n"
    "'grasp' (the default) is 0.3 s after the first part is held, a number is seconds from the\n"
    "start. Overlays, comma-separated: particles, bones, contacts, grasp, pair, all, none.\n"
    "Needs an X display; without $DISPLAY an Xvfb is started for the command.\n";

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
    std::string sceneName, taskId, out, overlayText = "none", cameraText = "trainee", at = "grasp",
                                        methodText = "ours";
    int width = 1280, height = 720;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool value = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            std::fputs(kRenderUsage, stdout);
            return kExitOk;
        } else if (a == "--scene" && value) {
            sceneName = args[++i];
        } else if (a == "--task" && value) {
            taskId = args[++i];
        } else if (a == "--out" && value) {
            out = args[++i];
        } else if (a == "--overlays" && value) {
            overlayText = args[++i];
        } else if (a == "--camera" && value) {
            cameraText = args[++i];
        } else if (a == "--at" && value) {
            at = args[++i];
        } else if (a == "--method" && value) {
            methodText = args[++i];
        } else if (a == "--size" && value) {
            const std::string s = args[++i];
            if (std::sscanf(s.c_str(), "%dx%d", &width, &height) != 2 || width < 16 ||
                height < 16 || width > 8192 || height > 8192) {
                std::fprintf(stderr,
                             "handson-cli render: --size needs WIDTHxHEIGHT (16 to 8192)\n");
                return kExitUsage;
            }
        } else {
            std::fprintf(stderr, "handson-cli render: unknown option or missing value '%s'\n\n%s",
                         a.c_str(), kRenderUsage);
            return kExitUsage;
        }
    }
    if (sceneName.empty() || out.empty()) {
        std::fprintf(stderr, "handson-cli render: --scene and --out are required\n\n%s",
                     kRenderUsage);
        return kExitUsage;
    }
    view::Overlays overlays;
    view::CameraPreset camera;
    InteractionMethod method;
    double atSeconds = -1.0;
    try {
        overlays = view::Overlays::parse(overlayText);
        camera = view::cameraPresetFromName(cameraText);
        method = methodFromName(methodText);
        if (at != "grasp") {
            char* end = nullptr;
            atSeconds = std::strtod(at.c_str(), &end);
            if (*end != '\0' || atSeconds < 0.0)
                throw std::invalid_argument("--at needs seconds >= 0 or 'grasp'");
        }
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli render: %s\n", e.what());
        return kExitUsage;
    }
    std::string why;
    if (!ensureDisplay(&why)) {
        std::fprintf(stderr, "handson-cli render: %s\n", why.c_str());
        return kExitInputError;
    }
    view::RenderRequest request;
    request.scene = sceneName;
    request.task = taskId;
    request.overlays = overlays;
    request.camera = camera;
    request.at = atSeconds;
    request.method = method;
    request.width = width;
    request.height = height;
    view::SceneView sceneView;
    view::RenderResult r;
    try {
        r = view::renderScene(sceneView, request, out);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli render: %s\n", e.what());
        return kExitInputError;
    }
    std::printf("rendered %s%s%s at %.2f s, %dx%d, overlays %s, camera %s: %s\n", r.scene.c_str(),
                r.task.empty() ? "" : "/", r.task.c_str(), r.shownAt, width, height,
                overlays.names().c_str(), cameraText.c_str(), out.c_str());
    return kExitOk;
}

}  // namespace handson::cli
