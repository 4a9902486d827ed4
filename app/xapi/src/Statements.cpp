#include <handson/xapi/Statements.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QDateTime>
#include <QString>

#include <cmath>
#include <cstdio>

namespace handson::xapi {
namespace {

using nlohmann::json;

std::string encode(const std::string& id) {
    return QString::fromStdString(id).toUtf8().toPercentEncoding().toStdString();
}

std::string extension(const char* name) {
    return std::string(kXapiBase) + "extensions/" + name;
}

// an ADL verb with its display in English and Chinese
json verb(const char* name, const char* zh) {
    return {{"id", std::string("http://adlnet.gov/expapi/verbs/") + name},
            {"display", {{"en-US", name}, {"zh-CN", zh}}}};
}

// `base` (ISO 8601 UTC) plus `seconds`, as ISO 8601 UTC with milliseconds; `base` when it does
// not parse
std::string timeAfter(const std::string& base, double seconds) {
    QDateTime t = QDateTime::fromString(QString::fromStdString(base), Qt::ISODateWithMs);
    if (!t.isValid()) return base;
    t = t.addMSecs(static_cast<qint64>(std::llround(seconds * 1000.0)));
    return t.toUTC().toString("yyyy-MM-ddTHH:mm:ss.zzzZ").toStdString();
}

bool looksLikeEmail(const std::string& s) {
    const auto at = s.find('@');
    if (at == std::string::npos || at == 0 || at + 1 >= s.size()) return false;
    if (s.find('@', at + 1) != std::string::npos) return false;
    if (s.find('.', at) == std::string::npos) return false;
    for (unsigned char c : s) {
        if (c <= ' ' || c == '<' || c == '>' || c == '"' || c == ',' || c == ';' || c >= 0x7f)
            return false;
    }
    return true;
}

}  // namespace

std::string statementUuid(const std::string& name) {
    // RFC 4122 section 4.3: SHA-1 of the namespace's 16 bytes and the name
    static const QByteArray ns = QByteArray::fromHex("5b3f0d1e8a2c4c7e9f4e6a1d2c3b4a59");
    QCryptographicHash h(QCryptographicHash::Sha1);
    h.addData(ns);
    h.addData(QByteArray::fromStdString(name));
    QByteArray b = h.result().left(16);
    b[6] = static_cast<char>((static_cast<unsigned char>(b[6]) & 0x0f) | 0x50);
    b[8] = static_cast<char>((static_cast<unsigned char>(b[8]) & 0x3f) | 0x80);
    const std::string hex = b.toHex().toStdString();
    return hex.substr(0, 8) + "-" + hex.substr(8, 4) + "-" + hex.substr(12, 4) + "-" +
           hex.substr(16, 4) + "-" + hex.substr(20, 12);
}

std::string isoDuration(double seconds) {
    if (!(seconds >= 0.0) || !std::isfinite(seconds)) seconds = 0.0;
    long long hundredths = std::llround(seconds * 100.0);
    const long long hours = hundredths / 360000;
    hundredths %= 360000;
    const long long minutes = hundredths / 6000;
    hundredths %= 6000;
    char s[32];
    if (hundredths % 100 == 0) {
        std::snprintf(s, sizeof s, "%lldS", hundredths / 100);
    } else {
        std::snprintf(s, sizeof s, "%lld.%02lldS", hundredths / 100, hundredths % 100);
        // "41.10S" is "41.1S"
        std::string t = s;
        if (t[t.size() - 2] == '0') t.erase(t.size() - 2, 1);
        std::snprintf(s, sizeof s, "%s", t.c_str());
    }
    std::string out = "PT";
    if (hours > 0) out += std::to_string(hours) + "H";
    if (hours > 0 || minutes > 0) out += std::to_string(minutes) + "M";
    return out + s;
}

std::string taskActivityId(const std::string& scene, const std::string& task) {
    return std::string(kXapiBase) + "activities/task/" + encode(scene) + "/" + encode(task);
}

std::string stepActivityId(const std::string& scene, const std::string& task,
                           const std::string& step) {
    return taskActivityId(scene, task) + "/step/" + encode(step);
}

TaskNames taskNames(const SceneDescription& scene, const std::string& taskId) {
    TaskNames out;
    const Task* task = scene.task(taskId);
    if (!task) return out;
    out.task["en-US"] = task->title.empty() ? task->id : task->title;
    for (const auto& [lang, text] : task->titles)
        out.task[lang] = text;
    for (const TaskStep& s : task->steps) {
        LanguageMap& m = out.steps[s.id];
        m["en-US"] = s.instruction.empty() ? s.id : s.instruction;
        for (const auto& [lang, text] : s.instructions)
            m[lang] = text;
    }
    return out;
}

std::vector<json> trialStatements(const StatementInput& in, const ActorOptions& options) {
    const records::TrialRecord& t = *in.trial;
    // the actor: an account on the home page (the trainee's id, or their pseudonym), or an
    // e-mail address
    if (options.pseudonymise && in.pseudonym.empty())
        throw StatementError("trial " + t.id + ": no pseudonym to send instead of the trainee");
    const std::string home = options.homePage.empty()
                                 ? std::string(kXapiBase) + "workstation/" + encode(t.workstation)
                                 : options.homePage;
    json actor = {{"objectType", "Agent"}};
    if (options.pseudonymise) {
        actor["account"] = {{"homePage", home}, {"name", in.pseudonym}};
    } else if (options.kind == ActorOptions::Kind::Mbox) {
        if (!looksLikeEmail(in.trainee.name)) {
            throw StatementError("trial " + t.id + ": trainee \"" + in.trainee.name +
                                 "\" has no e-mail address for an mbox actor (use the account "
                                 "actor, or name trainees by their e-mail addresses)");
        }
        actor["name"] = in.trainee.name;
        actor["mbox"] = "mailto:" + in.trainee.name;
    } else {
        actor["name"] = in.trainee.name;
        actor["account"] = {{"homePage", home}, {"name", t.traineeId}};
    }

    const std::string taskId = taskActivityId(t.scene, t.task);
    LanguageMap taskName = in.names.task;
    if (taskName.empty()) taskName["en-US"] = t.scene + " / " + t.task;
    const json taskActivity = {
        {"objectType", "Activity"},
        {"id", taskId},
        {"definition",
         {{"type", "http://adlnet.gov/expapi/activities/simulation"}, {"name", taskName}}}};
    const json extensions = {{extension("method"), t.method},
                             {extension("trial-number"), t.trialNumber},
                             {extension("drops"), t.drops},
                             {extension("flings"), t.flings},
                             {extension("wrong-order-attempts"), t.wrongOrder},
                             {extension("frame-rate-hz"), t.frameRateHz},
                             {extension("trial-id"), t.id}};
    json context = {{"platform", "HandsOn " + t.appVersion},
                    {"language", "en-US"},
                    {"extensions",
                     {{extension("scene"), t.scene},
                      {extension("workstation"), t.workstation},
                      {extension("method"), t.method},
                      {extension("trial-id"), t.id}}}};
    if (!t.sessionId.empty()) context["registration"] = t.sessionId;
    const auto statement = [&](const std::string& what, json v, json object,
                               const std::string& timestamp) {
        json s = {{"id", statementUuid(t.id + "/" + what)},
                  {"actor", actor},
                  {"verb", std::move(v)},
                  {"object", std::move(object)},
                  {"context", context},
                  {"timestamp", timestamp}};
        return s;
    };

    std::vector<json> out;
    out.push_back(statement("attempted", verb("attempted", "尝试"), taskActivity, t.startedAt));
    const double elapsed = [&] {
        const QDateTime a =
            QDateTime::fromString(QString::fromStdString(t.startedAt), Qt::ISODateWithMs);
        const QDateTime b =
            QDateTime::fromString(QString::fromStdString(t.endedAt), Qt::ISODateWithMs);
        return a.isValid() && b.isValid() ? static_cast<double>(a.msecsTo(b)) / 1000.0 : 0.0;
    }();
    for (const records::StepRecord& s : t.steps) {
        LanguageMap name;
        if (const auto it = in.names.steps.find(s.step); it != in.names.steps.end())
            name = it->second;
        if (name.empty()) name["en-US"] = s.step;
        json step = {{"objectType", "Activity"},
                     {"id", stepActivityId(t.scene, t.task, s.step)},
                     {"definition",
                      {{"type", "http://adlnet.gov/expapi/activities/objective"}, {"name", name}}}};
        json st = statement("step/" + std::to_string(s.index),
                            s.done ? verb("completed", "完成") : verb("interacted", "互动"), step,
                            timeAfter(t.startedAt, s.done ? s.doneAt : elapsed));
        st["context"]["contextActivities"] = {{"parent", json::array({taskActivity})}};
        json result = {{"completion", s.done}};
        if (s.done) result["duration"] = isoDuration(s.doneAt);
        if (s.wrongOrder > 0)
            result["extensions"][extension("wrong-order-attempts")] = s.wrongOrder;
        // a fastening step: what it was tightened to, how far it turned (docs/fastening.md)
        if (s.torqueNm) result["extensions"][extension("achieved-torque-nm")] = *s.torqueNm;
        if (s.turns) result["extensions"][extension("turns")] = *s.turns;
        if (s.torqueNm && s.overTorque) result["extensions"][extension("over-torque")] = true;
        st["result"] = result;
        out.push_back(st);
    }
    const bool completed = t.stepsTotal > 0 && t.stepsCompleted == t.stepsTotal;
    json result = {
        {"success", t.success},
        {"completion", completed},
        {"duration", isoDuration(t.completionTime ? *t.completionTime : elapsed)},
        {"score",
         {{"raw", t.stepsCompleted},
          {"min", 0},
          {"max", t.stepsTotal},
          {"scaled",
           t.stepsTotal > 0 ? static_cast<double>(t.stepsCompleted) / t.stepsTotal : 0.0}}},
        {"extensions", extensions}};
    if (completed) {
        json c = statement("completed", verb("completed", "完成"), taskActivity,
                           timeAfter(t.startedAt, t.completionTime.value_or(elapsed)));
        c["result"] = result;
        out.push_back(c);
    }
    json end = statement(t.success ? "passed" : "failed",
                         t.success ? verb("passed", "通过") : verb("failed", "未通过"),
                         taskActivity, t.endedAt.empty() ? t.startedAt : t.endedAt);
    end["result"] = result;
    out.push_back(end);
    return out;
}

}  // namespace handson::xapi
