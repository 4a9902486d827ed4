#include <handson/records/TrialData.h>

#include <handson/devices/Recording.h>
#include <handson/scenes/TaskScript.h>

#include <QByteArray>
#include <QHostInfo>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace handson::records {
namespace {

constexpr const char* kScriptFormat = "hand-script";
constexpr const char* kFramesFormat = "frames";
constexpr const char* kTraineeFormat = "closed-loop-trainee";

}  // namespace

StoredInput storeScript(const std::string& scriptText, const std::string& file,
                        std::optional<unsigned> seed, const std::string& description) {
    nlohmann::json j{{"script", scriptText}, {"file", file}};
    j["seed"] = seed ? nlohmann::json(*seed) : nlohmann::json(nullptr);
    return StoredInput{kScriptFormat, description, j.dump()};
}

StoredInput storeTrainee(const std::string& scriptText, const std::string& file,
                         const std::string& taskId, const TraineeOptions& options) {
    nlohmann::json j{
        {"script", scriptText}, {"file", file}, {"task", taskId}, {"seed", options.seed}};
    j["fumble_at"] = options.fumbleAt ? nlohmann::json(*options.fumbleAt) : nlohmann::json(nullptr);
    if (!options.variant.empty()) j["method"] = options.variant;
    j["reaim"] = options.reaim;
    return StoredInput{
        kTraineeFormat,
        "closed-loop trainee (seed " + std::to_string(options.seed) + ") following " + file,
        j.dump()};
}

void addTraineeEvents(TrialRecord& record, const TraineeTrial& trial) {
    for (const TraineeEvent& e : trial.events) {
        char lost[32];
        std::snprintf(lost, sizeof lost, "%.3f s lost", e.lost);
        record.events.push_back(
            EventRecord{0, e.time, std::string(traineeEventName(e.kind)), "", e.part, lost});
    }
    std::stable_sort(record.events.begin(), record.events.end(),
                     [](const EventRecord& a, const EventRecord& b) { return a.time < b.time; });
    int seq = 0;
    for (EventRecord& e : record.events)
        e.seq = seq++;
}

StoredInput storeFrames(const TrialInput& input) {
    // the controller method's wand states are not kept: a recording has none
    std::string lines;
    for (const HandFrame& f : input.frames) {
        lines += handFrameToJson(f);
        lines += '\n';
    }
    const QByteArray packed = qCompress(QByteArray::fromStdString(lines), 9);
    return StoredInput{kFramesFormat, input.description, packed.toStdString()};
}

TrialInput restoreInput(const StoredInput& stored, const SceneDescription& scene,
                        InteractionMethod method) {
    const std::string where = "the stored input (" + stored.description + ")";
    // a stored script's JSON: an object with its text and file name, at least
    const auto scriptJson = [&](const char* expected) {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(stored.data);
        } catch (const nlohmann::json::exception& e) {
            throw RecordingError(where + ": not JSON: " + e.what());
        }
        if (!j.is_object() || !j.contains("script") || !j["script"].is_string() ||
            !j.contains("file") || !j["file"].is_string())
            throw RecordingError(where + ": expected " + expected);
        return j;
    };
    if (stored.format == kScriptFormat) {
        nlohmann::json j = scriptJson("{script, file, seed}");
        std::optional<unsigned> seed;
        if (j.contains("seed") && !j["seed"].is_null()) seed = j["seed"].get<unsigned>();
        TrialInput input = scriptTrialInput(j["script"].get<std::string>(),
                                            j["file"].get<std::string>(), scene, method, seed);
        input.description = stored.description;
        return input;
    }
    if (stored.format == kTraineeFormat) {
        constexpr const char* kExpected = "{script, file, task, seed, fumble_at}";
        nlohmann::json j = scriptJson(kExpected);
        if (!j.contains("task") || !j["task"].is_string() || !j.contains("seed") ||
            !j["seed"].is_number_unsigned())
            throw RecordingError(where + ": expected " + kExpected);
        TraineeOptions options;
        options.seed = j["seed"].get<unsigned>();
        if (j.contains("fumble_at") && j["fumble_at"].is_number())
            options.fumbleAt = j["fumble_at"].get<double>();
        // a trial stored before trainees re-aimed a carry (no "reaim") replays without it
        options.reaim = j.contains("reaim") && j["reaim"].is_boolean() && j["reaim"].get<bool>();
        // an ablation's trial replays with its settings
        MethodVariant variant;
        variant.method = method;
        if (j.contains("method") && j["method"].is_string()) {
            try {
                variant = methodVariantFromName(j["method"].get<std::string>());
            } catch (const std::invalid_argument& e) {
                throw RecordingError(where + ": " + e.what());
            }
            options.variant = variant.name();
        }
        // the trainee reacts to the scene: its frames are those it gives when run again
        TrialInput input =
            runTraineeTrial(scene, j["task"].get<std::string>(), j["script"].get<std::string>(),
                            j["file"].get<std::string>(), variant.method, options, {},
                            variant.settings())
                .input;
        input.description = stored.description;
        return input;
    }
    if (stored.format == kFramesFormat) {
        const QByteArray raw = qUncompress(QByteArray::fromStdString(stored.data));
        if (raw.isEmpty() && !stored.data.empty())
            throw RecordingError(where + ": the compressed frames are damaged");
        TrialInput input;
        input.description = stored.description;
        std::istringstream in(raw.toStdString());
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            if (line.empty()) continue;
            input.frames.push_back(handFrameFromJson(line, where + ":" + std::to_string(n)));
        }
        return input;
    }
    throw RecordingError(where + ": unknown input format '" + stored.format +
                         "' (hand-script, closed-loop-trainee or frames)");
}

double achievedFrameRate(const TrialReport& report) {
    if (report.stepMsMean <= 0.0) return report.inputRateHz;
    return std::min(report.inputRateHz, 1000.0 / report.stepMsMean);
}

TrialRecord recordFromReport(const TrialReport& report, const std::string& traineeId,
                             const std::string& sessionId, StoredInput input) {
    TrialRecord t;
    t.traineeId = traineeId;
    t.sessionId = sessionId;
    t.scene = report.scene;
    t.task = report.task;
    t.method = report.method;
    if (report.success) t.completionTime = report.completionTime;
    t.success = report.success;
    t.stepsCompleted = report.stepsCompleted;
    t.stepsTotal = report.stepsTotal;
    t.frameRateHz = achievedFrameRate(report);
    t.frameMsMean = report.stepMsMean;
    t.frameMsP50 = report.stepMsP50;
    t.frameMsP99 = report.stepMsP99;
    t.frames = report.frames;
    t.drops = report.drops;
    t.flings = report.flings;
    t.wrongOrder = report.wrongOrder;
    t.maxPenetrationMm = report.maxPenetrationMm;
    t.maxSlipMm = report.maxSlipMm;
    t.appVersion = appVersion();
    t.workstation = workstationName();
    t.input = std::move(input);
    for (std::size_t i = 0; i < report.steps.size(); ++i) {
        const StepProgress& p = report.steps[i];
        StepRecord r{static_cast<int>(i),
                     i < report.stepIds.size() ? report.stepIds[i] : "",
                     p.done,
                     p.availableAt,
                     p.doneAt,
                     p.wrongOrder,
                     std::nullopt,
                     std::nullopt,
                     false};
        if (p.fastening) {
            r.torqueNm = p.torque;
            r.turns = p.turns;
            r.overTorque = p.overTorque;
        }
        t.steps.push_back(std::move(r));
    }
    int seq = 0;
    for (const TaskEvent& e : report.events) {
        t.events.push_back(EventRecord{seq++, e.time, std::string(taskEventName(e.kind)), e.step,
                                       e.part, e.detail});
    }
    return t;
}

std::string appVersion() {
    return HANDSON_VERSION;
}

std::string workstationName() {
    return QHostInfo::localHostName().toStdString();
}

}  // namespace handson::records
