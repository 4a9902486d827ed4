#pragma once
// xAPI statements for a trial (issue 17): what a training simulator sends a learning record
// store (xAPI 1.0.3, IEEE 9274.1.1-2023) so that a learning management system can show a
// trainee's trials. For each trial: "attempted" the task; per step "completed" (done) or
// "interacted" (not done); then "completed" the task when every step was done, and "passed"
// or "failed". The trainee is the actor (an account on the workstation's home page, or an
// e-mail address, or a pseudonym when the trainer asks); the task and its steps are
// activities with stable ids and names in English and Chinese; the result carries success,
// completion, duration (ISO 8601) and a score; extensions (IRIs under kXapiBase) carry the
// method, drops, flings, wrong-order attempts and frame rate. Every statement has a UUID made
// from the trial's id and what it says, so that sending twice stores once. docs/xapi.md.

#include <handson/records/Records.h>
#include <handson/scenes/Scene.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace handson::xapi {

/// The project's own IRIs: activities, extensions and the workstation's default home page.
constexpr const char* kXapiBase = "https://w3id.org/handson/xapi/";
constexpr const char* kXapiVersion = "1.0.3";

/// A trial that cannot become statements (an mbox actor for a trainee whose name is no e-mail
/// address); the message names the trial and the trainee's problem.
class StatementError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct ActorOptions {
    enum class Kind { Account, Mbox };
    Kind kind = Kind::Account;
    /// Account: the home page of the system the account is on (the workstation's, or the
    /// company's LMS); empty: kXapiBase + "workstation/" + the trial's workstation.
    std::string homePage;
    /// The trainee's pseudonym (records::pseudonym of the database's salt) instead of their id
    /// and name. With Mbox, the pseudonym's account is used (an e-mail address is a name).
    bool pseudonymise = false;
};

/// The names a trial's activities get, by language tag ("en-US", "zh-CN").
using LanguageMap = std::map<std::string, std::string>;

/// What a trial's statements say of its task, beyond the record: its title and steps'
/// instructions in each language (from the scene; empty when the scene is not known).
struct TaskNames {
    LanguageMap task;
    std::map<std::string, LanguageMap> steps;  ///< by step id
};
/// The names of `taskId` in `scene`: the title ("en-US") and every translation the scene file
/// gives ("titles", "instructions"); empty maps for a task the scene does not have.
TaskNames taskNames(const SceneDescription& scene, const std::string& taskId);

struct StatementInput {
    const records::TrialRecord* trial = nullptr;
    records::Trainee trainee;  ///< the trial's trainee (name for the actor)
    std::string pseudonym;     ///< when ActorOptions::pseudonymise
    TaskNames names;
};

/// The statements of one trial, in the order they happened. Throws StatementError.
std::vector<nlohmann::json> trialStatements(const StatementInput& input, const ActorOptions& actor);

/// A name-based UUID (version 5, SHA-1) of `name` in HandsOn's namespace: the id of a
/// statement, the same for the same trial and statement every time.
std::string statementUuid(const std::string& name);

/// ISO 8601 duration of `seconds` ("PT41.18S", "PT1M5.5S", "PT1H0M3S"), to the hundredth.
std::string isoDuration(double seconds);

/// Activity ids: kXapiBase + "activities/task/SCENE/TASK" and + "/step/STEP", each id
/// percent-encoded.
std::string taskActivityId(const std::string& scene, const std::string& task);
std::string stepActivityId(const std::string& scene, const std::string& task,
                           const std::string& step);

}  // namespace handson::xapi
