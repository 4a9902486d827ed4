// handson-cli grasp-replay: real recorded human grasps (hand-object recordings such as
// ../shared/real-grasps/) played through the virtual hand with each method, scored as the
// person did it (docs/real-grasps.md).

#include <handson/graspreplay/GraspReplay.h>
#include <handson/records/Export.h>

#include <unistd.h>

#include <cstdio>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kUsage =
    "usage: handson-cli grasp-replay FILE|DIR... [--method M|all] [--json] [--csv FILE]\n"
    "                                [--out-json FILE] [--grasp-rule R]\n"
    "                                [--gesture-rule R] [--no-force-balance]\n"
    "                                [--no-load-phase] [--no-finger-stop] [--jobs N]\n"
    "                                [--trace]\n"
    "\n"
    "Plays hand-object recordings (a person's 21 hand joints and the object's mesh, mass and\n"
    "pose per frame; docs/real-grasps.md) through the virtual hand: the hand follows the\n"
    "person's joints, the object (a mesh part with its real mass) starts where the person's\n"
    "did, and the method decides whether it is picked up and held. Each run is scored: lifted,\n"
    "held at the end (within 3 cm of where the person had it), the follow error over the\n"
    "person's hold, the time to the first grasp, each loss with its reason, penetration, grip\n"
    "force, frame cost. Prints a table per object and method and per half of the data set\n"
    "(subject 01: what the method was decided on; subject 02: reported apart).\n"
    "\n"
    "  FILE|DIR        recordings, or folders searched for them (recursively)\n"
    "  --method M      ours, physics, gesture, or all of them (default: ours); the controller\n"
    "                  has no trigger in a recorded hand\n"
    "  --json          print one JSON object (every run and the tallies) instead of the table\n"
    "  --out-json FILE also write that JSON to FILE\n"
    "  --csv FILE      write one row per run to FILE ('-' for stdout)\n"
    "  --grasp-rule R  how ours decides what is held: tracked-contacts (default here: the\n"
    "                  tracked digits within 10 mm of the part) or skin-aperture (the\n"
    "                  workstation's rule today: the skin's contacts, let go when the pinch\n"
    "                  opens 15 mm)\n"
    "  --no-force-balance  the tracked rule with eq. 3's pairs only (the ablation): no\n"
    "                  grasp from all the bones balancing the weight together\n"
    "  --no-load-phase the tracked rule carries a part from the moment it grasps it (the\n"
    "                  ablation): no load phase in which the fingers settle on a part that\n"
    "                  still stands until the hand lifts it\n"
    "  --no-finger-stop the tracked rule's hand touches with its fingers where the tracker\n"
    "                  puts them, inside what it holds (the ablation): no finger stopped at\n"
    "                  the held part's surface\n"
    "  --gesture-rule R  how gesture binding grabs: grab-classifier (default here: the Leap\n"
    "                  Interaction Engine's heuristic) or strength (grab or pinch above 0.8)\n"
    "  --jobs N        runs on N threads (default: the machine's cores); results do not\n"
    "                  depend on it\n"
    "  --trace         print every frame of every run to stderr (one file is best)\n"
    "\n"
    "exit status: 0 done, 1 a recording could not be read or a file written, 2 bad options\n";

bool showProgress = false;

void progress(long done, long total) {
    if (!showProgress) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(kWidth * done / std::max(1L, total));
    std::fprintf(stderr, "\r  [%.*s%*s] %ld / %ld runs", filled, "##############################",
                 kWidth - filled, "", done, total);
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
}

}  // namespace

int graspReplayCommand(const std::vector<std::string>& args) {
    std::vector<std::string> inputs;
    std::string method = "ours", csv, outJson;
    bool json = false, trace = false;
    long jobs = 0;
    GraspRule rule = GraspRule::TrackedContacts;
    GestureRule gestureRule = GestureRule::GrabClassifier;
    bool forceBalance = true;
    bool loadPhase = true;
    bool fingerStop = true;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const auto value = [&](const char* name) -> const std::string* {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "grasp-replay: %s needs a value\n", name);
                return nullptr;
            }
            return &args[++i];
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return kExitOk;
        } else if (a == "--method") {
            const std::string* v = value("--method");
            if (!v) return kExitUsage;
            method = *v;
        } else if (a == "--csv") {
            const std::string* v = value("--csv");
            if (!v) return kExitUsage;
            csv = *v;
        } else if (a == "--out-json") {
            const std::string* v = value("--out-json");
            if (!v) return kExitUsage;
            outJson = *v;
        } else if (a == "--jobs") {
            const std::string* v = value("--jobs");
            if (!v) return kExitUsage;
            if (!wholeNumber(*v, 1, 256, &jobs)) {
                std::fprintf(stderr, "grasp-replay: --jobs must be a whole number from 1 to 256\n");
                return kExitUsage;
            }
        } else if (a == "--grasp-rule") {
            const std::string* v = value("--grasp-rule");
            if (!v) return kExitUsage;
            try {
                rule = graspRuleFromName(*v);
            } catch (const std::invalid_argument& e) {
                std::fprintf(stderr, "grasp-replay: %s\n", e.what());
                return kExitUsage;
            }
        } else if (a == "--gesture-rule") {
            const std::string* v = value("--gesture-rule");
            if (!v) return kExitUsage;
            try {
                gestureRule = gestureRuleFromName(*v);
            } catch (const std::invalid_argument& e) {
                std::fprintf(stderr, "grasp-replay: %s\n", e.what());
                return kExitUsage;
            }
        } else if (a == "--no-force-balance") {
            forceBalance = false;
        } else if (a == "--no-load-phase") {
            loadPhase = false;
        } else if (a == "--no-finger-stop") {
            fingerStop = false;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--trace") {
            trace = true;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "grasp-replay: unknown option %s\n%s", a.c_str(), kUsage);
            return kExitUsage;
        } else {
            inputs.push_back(a);
        }
    }
    if (inputs.empty()) {
        std::fprintf(stderr, "grasp-replay: no recordings given\n%s", kUsage);
        return kExitUsage;
    }
    std::vector<InteractionMethod> methods;
    if (method == "all") {
        methods = {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Physics};
    } else if (method == "controller") {
        std::fprintf(stderr,
                     "grasp-replay: the recordings hold hands, not controllers: the "
                     "controller has no trigger to press (ours, physics, gesture, all)\n");
        return kExitUsage;
    } else {
        try {
            methods = {methodFromName(method)};
        } catch (const std::invalid_argument&) {
            std::fprintf(stderr,
                         "grasp-replay: unknown method '%s' (ours, physics, gesture, controller, "
                         "all)\n",
                         method.c_str());
            return kExitUsage;
        }
    }
    const std::vector<std::string> files = graspreplay::findRecordings(inputs);
    if (files.empty()) {
        std::fprintf(stderr, "grasp-replay: no hand-object recordings in %s\n", inputs[0].c_str());
        return kExitInputError;
    }
    graspreplay::ReplayOptions options;
    options.settings.graspRule = rule;
    options.settings.gestureRule = gestureRule;
    options.settings.forceBalance = forceBalance;
    if (!loadPhase) options.settings.liftOnsetSpeed = 0.0;
    if (!fingerStop) options.settings.heldFingerDepth = -1.0;
    if (trace) {
        options.trace = stderr;
        jobs = 1;
    }
    showProgress = !trace && isatty(fileno(stderr));
    const std::vector<graspreplay::ReplayResult> results =
        graspreplay::replayAll(files, methods, options, static_cast<int>(jobs), progress);
    bool bad = false;
    for (const auto& r : results)
        bad = bad || !r.error.empty();
    try {
        const std::string j = json || !outJson.empty() ? graspreplay::resultsJson(results) : "";
        if (!outJson.empty()) records::writeFileWhole("--out-json", outJson, j + "\n");
        if (!csv.empty()) {
            const std::string text = graspreplay::resultsCsv(results);
            if (csv == "-") {
                std::fwrite(text.data(), 1, text.size(), stdout);
            } else {
                records::writeFileWhole("--csv", csv, text);
            }
        }
        if (json) {
            std::printf("%s\n", j.c_str());
        } else if (csv != "-") {
            std::printf("%zu recordings, %zu runs\n\n%s", files.size(), results.size(),
                        graspreplay::resultsTable(results).c_str());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "grasp-replay: %s\n", e.what());
        return kExitInputError;
    }
    if (bad) {
        for (const auto& r : results) {
            if (!r.error.empty()) std::fprintf(stderr, "grasp-replay: %s\n", r.error.c_str());
        }
        return kExitInputError;
    }
    return kExitOk;
}

}  // namespace handson::cli
