// handson-cli grasp-matrix: what the hand holds, measured over shape families, sizes, masses,
// grasp types, carry speeds and tracking dropouts, with every interaction method
// (docs/grasp-matrix.md).

#include <handson/core/HandSettings.h>
#include <handson/grasplab/GraspMatrix.h>
#include <handson/records/Export.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kGraspMatrixUsage =
    "usage: handson-cli grasp-matrix [--quick] [--methods LIST] [--family NAME] [--size MM]\n"
    "                                [--grasp TYPE] [--mass G] [--speed M/S] [--dropout MS]\n"
    "                                [--jobs N] [--json FILE] [--markdown FILE] [--trials]\n"
    "                                [--grasp-rule R] [--gesture-rule R]\n"
    "                                [--no-force-balance] [--trace]\n"
    "\n"
    "Runs the grasp matrix: each cell is one scripted trial (a part settles on the bench or its\n"
    "stand, a hand reaches where it lies, grasps it, lifts it 10 cm, carries it 30 cm and puts\n"
    "it down), for every method. Prints, per family and method, the share of the cells a real\n"
    "hand can hold that succeeded, with the drops and flings.\n"
    "\n"
    "  --quick          one cell per family, size and grasp type (@QUICK@) instead of the full\n"
    "                   matrix (@FULL@ cells)\n"
    "  --methods LIST   comma-separated: ours, physics, gesture, controller (default: all)\n"
    "  --size MM        only the cells of this size (mm)\n"
    "  --family NAME    only this family (box, cylinder, sphere, 'hex bolt', washer,\n"
    "                   'thin plate', 'long shaft', disc, ring, handle)\n"
    "  --grasp TYPE     only this grasp type (pinch, tripod, power, 'two hands', hook,\n"
    "                   lateral)\n"
    "  --mass G         only the cells of this mass (grams, within 1 %: as --trials prints)\n"
    "  --speed M/S      only the cells of this carry speed (0.2, 1, 2)\n"
    "  --dropout MS     only the cells with this tracking dropout (0, 150)\n"
    "  --grasp-rule R   ours' rule: skin-aperture (default) or tracked-contacts\n"
    "  --gesture-rule R gesture's rule: strength (default) or grab-classifier\n"
    "  --no-force-balance  the tracked rule with eq. 3's pairs only (the ablation)\n"
    "  --jobs N         trials run on N threads (default: the machine's cores); the results\n"
    "                   do not depend on it\n"
    "  --json FILE      every trial and the tallies as JSON ('-' for stdout)\n"
    "  --markdown FILE  the table as Markdown\n"
    "  --trials         print every trial that a hand can hold and that failed\n"
    "  --trace          run the cells one by one and print every frame (grasp state, grip\n"
    "                   force, part and palm): with the filters above, to see one cell fail\n"
    "\n"
    "exit status: 0 done, 1 a file could not be written, 2 bad options\n";

void progress(long done, long total) {
    if (done % 50 == 0 || done == total) std::fprintf(stderr, "  %ld / %ld trials\r", done, total);
    if (done == total) std::fputc('\n', stderr);
}

// The usage, with the matrices' sizes as they are built (so that it cannot fall behind them).
std::string graspMatrixUsage() {
    std::string s = kGraspMatrixUsage;
    const auto put = [&s](const std::string& token, std::size_t n) {
        const std::size_t at = s.find(token);
        if (at != std::string::npos) s.replace(at, token.size(), std::to_string(n));
    };
    put("@QUICK@", grasplab::quickMatrix().size());
    put("@FULL@", grasplab::standardMatrix().size());
    return s;
}

// `text` to stdout ('-') or to `file`, whole or not at all (the records' writer; it throws
// naming the file)
void writeText(const char* option, const std::string& file, const std::string& text) {
    if (file == "-") {
        std::fwrite(text.data(), 1, text.size(), stdout);
    } else {
        records::writeFileWhole(option, file, text);
    }
}

// a positive (or, with `zeroOk`, non-negative) number, the whole of `text`
bool parseAmount(const std::string& text, bool zeroOk, double* out) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used != text.size() || !std::isfinite(v) || v < 0.0 || (!zeroOk && v == 0.0)) {
            return false;
        }
        *out = v;
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

}  // namespace

int graspMatrixCommand(const std::vector<std::string>& args) {
    bool quick = false, listTrials = false, trace = false;
    HandSettings base;
    std::vector<InteractionMethod> methods = {InteractionMethod::Ours, InteractionMethod::Physics,
                                              InteractionMethod::Gesture,
                                              InteractionMethod::Controller};
    std::optional<grasplab::Family> family;
    int jobs = 0;
    double sizeMm = 0.0, massG = 0.0, speed = 0.0, dropoutMs = -1.0;
    std::optional<grasplab::GraspType> grasp;
    // the filters that take an amount: where it goes, in what unit, whether 0 is one
    struct Amount {
        const char* option;
        double* value;
        const char* unit;
        bool zeroOk;
    };
    const Amount amounts[] = {{"--size", &sizeMm, "millimetres", false},
                              {"--mass", &massG, "grams", false},
                              {"--speed", &speed, "metres a second", false},
                              {"--dropout", &dropoutMs, "milliseconds", true}};
    const auto amountOption = [&](const std::string& option) -> const Amount* {
        for (const Amount& m : amounts) {
            if (option == m.option) return &m;
        }
        return nullptr;
    };
    std::string json, markdown;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> const std::string* {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "handson-cli grasp-matrix: %s needs a value\n", a.c_str());
                return nullptr;
            }
            return &args[++i];
        };
        if (a == "--help" || a == "-h") {
            std::fputs(graspMatrixUsage().c_str(), stdout);
            return kExitOk;
        } else if (a == "--quick") {
            quick = true;
        } else if (a == "--trace") {
            trace = true;
        } else if (a == "--trials") {
            listTrials = true;
        } else if (a == "--no-force-balance") {
            base.forceBalance = false;
        } else if (a == "--grasp-rule" || a == "--gesture-rule") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            try {
                if (a == "--grasp-rule") {
                    base.graspRule = graspRuleFromName(*v);
                } else {
                    base.gestureRule = gestureRuleFromName(*v);
                }
            } catch (const std::invalid_argument& e) {
                std::fprintf(stderr, "handson-cli grasp-matrix: %s\n", e.what());
                return kExitUsage;
            }
        } else if (a == "--methods") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            methods.clear();
            std::stringstream list(*v);
            std::string name;
            while (std::getline(list, name, ',')) {
                try {
                    methods.push_back(methodFromName(name));
                } catch (const std::invalid_argument&) {
                    std::fprintf(stderr, "handson-cli grasp-matrix: unknown method '%s'\n",
                                 name.c_str());
                    return kExitUsage;
                }
            }
            if (methods.empty()) {
                std::fputs("handson-cli grasp-matrix: --methods names none\n", stderr);
                return kExitUsage;
            }
        } else if (a == "--family") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            family = grasplab::familyFromName(*v);
            if (!family) {
                std::fprintf(stderr, "handson-cli grasp-matrix: unknown family '%s'\n", v->c_str());
                return kExitUsage;
            }
        } else if (const Amount* amount = amountOption(a)) {
            const std::string* v = value();
            if (!v) return kExitUsage;
            if (!parseAmount(*v, amount->zeroOk, amount->value)) {
                std::fprintf(stderr, "handson-cli grasp-matrix: %s wants %s, not '%s'\n", a.c_str(),
                             amount->unit, v->c_str());
                return kExitUsage;
            }
        } else if (a == "--grasp") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            for (grasplab::GraspType g : grasplab::kGraspTypes) {
                if (*v == grasplab::graspTypeName(g)) grasp = g;
            }
            if (!grasp) {
                std::fprintf(stderr, "handson-cli grasp-matrix: unknown grasp type '%s'\n",
                             v->c_str());
                return kExitUsage;
            }
        } else if (a == "--jobs") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            long n = 0;
            if (!wholeNumber(*v, 1, 1024, &n)) {
                std::fprintf(stderr, "handson-cli grasp-matrix: --jobs wants 1 to 1024, not '%s'\n",
                             v->c_str());
                return kExitUsage;
            }
            jobs = static_cast<int>(n);
        } else if (a == "--json") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            json = *v;
        } else if (a == "--markdown") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            markdown = *v;
        } else {
            std::fprintf(stderr, "handson-cli grasp-matrix: unknown option '%s'\n\n%s", a.c_str(),
                         graspMatrixUsage().c_str());
            return kExitUsage;
        }
    }
    std::vector<grasplab::Cell> cells =
        quick ? grasplab::quickMatrix() : grasplab::standardMatrix();
    // each filter keeps the cells it names (none given: all)
    const auto keep = [&](const grasplab::Cell& c) {
        const auto near = [](double a, double b, double rel) {
            return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b)) + 1e-9;
        };
        return (!family || c.family == *family) && (!grasp || c.grasp == *grasp) &&
               (sizeMm <= 0.0 || near(c.size * 1000.0, sizeMm, 1e-6)) &&
               (massG <= 0.0 || near(c.mass * 1000.0, massG, 0.01)) &&
               (speed <= 0.0 || near(c.carrySpeed, speed, 1e-6)) &&
               (dropoutMs < 0.0 || near(c.dropout * 1000.0, dropoutMs, 1e-6));
    };
    cells.erase(std::remove_if(cells.begin(), cells.end(),
                               [&](const grasplab::Cell& c) { return !keep(c); }),
                cells.end());
    if (cells.empty()) {
        std::fputs("handson-cli grasp-matrix: no cell of the matrix matches the filters\n", stderr);
        return kExitUsage;
    }
    if (trace) {
        // one line a frame of every trial, one after another (no threads)
        for (const grasplab::Cell& c : cells) {
            for (InteractionMethod m : methods) {
                std::printf("# %s, %s\n", c.label().c_str(), std::string(methodName(m)).c_str());
                grasplab::runCell(c, m, stdout, base);
            }
        }
        return kExitOk;
    }
    std::fprintf(stderr, "grasp matrix: %zu cells x %zu methods\n", cells.size(), methods.size());
    const auto results = grasplab::runMatrix(cells, methods, jobs, progress, base);
    if (listTrials) {
        for (const auto& r : results) {
            if (!r.holdable || r.outcome.success) continue;
            const auto& o = r.outcome;
            std::printf(
                "FAILED %-10s %s: lifted %d held %d grasps %ld drops %ld flings %ld "
                "slip %.1f mm place %.1f mm rest drift %.1f mm\n",
                std::string(methodName(r.method)).c_str(), r.cell.label().c_str(), o.lifted,
                o.heldThrough, o.grasps, o.drops, o.flings, o.maxSlip * 1000, o.placeError * 1000,
                o.restDrift * 1000);
        }
    }
    if (json != "-") std::fputs(grasplab::matrixMarkdown(results).c_str(), stdout);
    if (!json.empty()) writeText("--json", json, grasplab::matrixJson(results));
    if (!markdown.empty()) writeText("--markdown", markdown, grasplab::matrixMarkdown(results));
    return kExitOk;
}

}  // namespace handson::cli
