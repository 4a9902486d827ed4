#pragma once
// Trainee records: trainees, sessions, trials with their steps and events, questionnaires,
// trainer accounts. Stored through Qt SQL in SQLite (WAL) or PostgreSQL with one schema and
// one behaviour; every trial is written in one transaction; a trial that cannot be written
// (server unreachable, disk full) goes to a local outbox and is sent later, exactly once.
// Qt stays out of this header.

#include <handson/records/Database.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace handson::records {

/// The schema version this program writes. Older databases are migrated on open; a newer one
/// is refused (DatabaseError) and left untouched.
constexpr int kSchemaVersion = 3;

/// Reading someone else's data, or a trainer's action without a trainer.
class AccessDenied : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct Trainee {
    std::string id;  ///< a UUID: the same trainee on every workstation and server
    std::string name;
    std::string createdAt;  ///< ISO 8601 UTC
};

/// The paper's four questionnaire items, each 0-10, and free text.
struct Questionnaire {
    int comprehensibility = 0;
    int complexity = 0;
    int stability = 0;
    int similarity = 0;  ///< similarity to real operation
    std::string comment;
    std::string answeredAt;  ///< ISO 8601 UTC; filled in when empty
};

struct StepRecord {
    int index = 0;
    std::string step;  ///< the step's id in the task
    bool done = false;
    double availableAt = -1.0;  ///< s from the start; -1: never available
    double doneAt = 0.0;        ///< s from the start (when done)
    int wrongOrder = 0;
    /// a fastening step (docs/fastening.md): the achieved torque (N·m) and the turns; empty for
    /// other steps
    std::optional<double> torqueNm;
    std::optional<double> turns;
    bool overTorque = false;  ///< tightened past its tolerance
};

struct EventRecord {
    int seq = 0;
    double time = 0.0;  ///< s from the start
    /// step_done, grasp, release, snap, drop, wrong_order, succeeded, failed; a closed-loop
    /// trainee's trainee_regrasp, trainee_replace, trainee_give_up,
    /// trainee_regrasp_to_turn, trainee_step, trainee_ray_grab, trainee_reaim
    std::string kind;
    std::string step, part, detail;
};

/// What a trial was driven by, kept with it so that it can be replayed.
struct StoredInput {
    std::string format;  ///< "hand-script" (script text + trainee seed) or "frames" (recorded)
    std::string description;
    std::string data;  ///< hand-script: JSON {script, file, seed}; frames: zlib of JSON lines
};

struct TrialRecord {
    std::string id;  ///< a UUID; made by saveTrial when empty
    std::string traineeId, sessionId;
    std::string scene, task, method;
    int trialNumber = 0;  ///< 1, 2, ... per trainee, task and method; 0: saveTrial numbers it
    std::string startedAt, endedAt;        ///< ISO 8601 UTC
    std::optional<double> completionTime;  ///< s, when it succeeded
    bool success = false;
    int stepsCompleted = 0, stepsTotal = 0;
    double frameRateHz = 0.0;  ///< frames a second the trial ran at
    double frameMsMean = 0.0;  ///< simulation time per frame
    double frameMsP50 = 0.0;
    double frameMsP99 = 0.0;
    long frames = 0;
    long drops = 0, flings = 0;
    int wrongOrder = 0;
    double maxPenetrationMm = 0.0;
    double maxSlipMm = 0.0;  ///< largest slip of a held part relative to the hand
    std::string appVersion;
    std::string workstation;
    StoredInput input;
    std::vector<StepRecord> steps;
    std::vector<EventRecord> events;
    std::optional<Questionnaire> questionnaire;
};

struct Session {
    std::string id, traineeId, startedAt, workstation;
};

/// Who is looking. Only Records makes one: asTrainee() for the trainee at the workstation,
/// asTrainer() after checking a trainer's password.
class Viewer {
  public:
    enum class Role { Trainee, Trainer };
    Role role() const { return role_; }
    bool isTrainer() const { return role_ == Role::Trainer; }
    const std::string& traineeId() const { return traineeId_; }  ///< Trainee role
    const std::string& trainerName() const { return trainerName_; }

  private:
    friend class Records;
    Viewer(Role role, std::string traineeId, std::string trainerName)
        : role_(role), traineeId_(std::move(traineeId)), trainerName_(std::move(trainerName)) {}
    Role role_;
    std::string traineeId_, trainerName_;
};

struct SaveResult {
    enum class Where { Stored, Queued };
    Where where = Where::Stored;
    std::string trialId;
    std::string reason;  ///< where it was queued and why
};

struct TrialFilter {
    std::string scene, task, method, traineeId;  ///< empty: any
};

struct OpenOptions {
    /// The local outbox for trials that could not be written (SQLite). Empty: beside a SQLite
    /// database ("FILE.outbox"), or in the user's data folder for a server.
    std::string outboxPath;
    /// Open only up to this schema version (tests of the migrations); 0: kSchemaVersion.
    int migrateTo = 0;
    /// PBKDF2 iterations for new trainer passwords (the stored hash keeps its own count).
    int passwordIterations = 200000;
    /// s; after kFreeSignInFailures failed trainer sign-ins in a row, the next waits this long,
    /// doubling with each further failure, up to signInBackoffMaxSeconds
    double signInBackoffSeconds = 2.0;
    double signInBackoffMaxSeconds = 300.0;
};

/// Failed trainer sign-ins in a row that cost no waiting.
constexpr int kFreeSignInFailures = 5;

/// Why `name` cannot be a trainee's name, or nothing. Names are stored exactly as given: an
/// empty name, one with a control character (a tab or line break) or with a space at either
/// end is refused, never trimmed.
std::optional<std::string> traineeNameProblem(const std::string& name);

class Records {
  public:
    /// Opens (creating a SQLite file and its folder on first use) and migrates. A server that
    /// cannot be reached is not an error: trials go to the outbox until it is back, and reads
    /// throw DatabaseError. A bad URL, a file that is not a database, or a schema newer than
    /// this program throws DatabaseError.
    static std::unique_ptr<Records> open(const std::string& url, const OpenOptions& options = {});
    ~Records();
    Records(const Records&) = delete;
    Records& operator=(const Records&) = delete;

    const DatabaseUrl& url() const;
    bool connected() const;
    int schemaVersion() const;  ///< of the database (0 while unreachable)

    // --- the trainee at the workstation: no password -----------------------------------
    /// The trainee of that name, created if new (names are unique and stored exactly as given;
    /// a name traineeNameProblem() refuses throws std::invalid_argument).
    Trainee ensureTrainee(const std::string& name);
    std::vector<Trainee> trainees();
    std::optional<Trainee> traineeByName(const std::string& name);
    Session startSession(const std::string& traineeId, const std::string& workstation = "");
    /// 1 + the trials this trainee has of the task with the method.
    int nextTrialNumber(const std::string& traineeId, const std::string& scene,
                        const std::string& task, const std::string& method);
    /// The ids of the trials this trainee has, by "SCENE/TASK/METHOD/NUMBER" (trialKey: what
    /// a resumed experiment skips). Throws DatabaseError while the database cannot be reached.
    std::map<std::string, std::string> storedTrialKeys(const std::string& traineeId);
    /// Writes the trial (steps, events, questionnaire) in one transaction; first sends whatever
    /// waits in the outbox. Never loses the trial: when it cannot be written it is queued.
    SaveResult saveTrial(TrialRecord trial);
    /// Saves (or replaces) the questionnaire of a trial already stored.
    void saveQuestionnaire(const std::string& trialId, const Questionnaire& answers);
    /// Sends the outbox's trials (each once: a trial already on the server is skipped). Returns
    /// how many were sent; entries that still fail stay.
    int flushOutbox();
    int outboxSize() const;

    // --- who may see what ------------------------------------------------------------------
    Viewer asTrainee(const std::string& traineeId) const;
    /// Throws AccessDenied for an unknown trainer or a wrong password (the same message, the
    /// same PBKDF2 work), and, after kFreeSignInFailures failures in a row, for every try
    /// within the back-off window (saying how long to wait, checking no password).
    Viewer asTrainer(const std::string& name, const std::string& password);
    bool hasTrainers();
    /// Adds a trainer. The first trainer may be added by anyone; later ones only by a trainer.
    void addTrainer(const std::string& name, const std::string& password,
                    const Viewer* by = nullptr);
    void setTrainerPassword(const Viewer& trainer, const std::string& password);

    /// The trials the viewer may see (a trainee: their own), oldest first, with steps, events
    /// and questionnaire. `withInput` also loads the stored input.
    std::vector<TrialRecord> trials(const Viewer& viewer, const TrialFilter& filter = {},
                                    bool withInput = false);
    std::optional<TrialRecord> trial(const Viewer& viewer, const std::string& id);
    /// Trainer only. Returns whether the trial existed.
    bool deleteTrial(const Viewer& viewer, const std::string& id);
    /// Trainer only: everyone's trainees (names included).
    std::vector<Trainee> allTrainees(const Viewer& viewer);
    /// The database's secret salt for pseudonyms (trainer only; never exported).
    std::string pseudonymSalt(const Viewer& viewer);
    /// The trainee's pseudonym (records::pseudonym with the database's salt, which stays
    /// inside): what learning records name a trainee by when the trainer asks (app/xapi).
    std::string pseudonymOf(const std::string& traineeId);

  private:
    std::pair<int, double> signInFailures();  ///< in a row, and the last one's Unix time
    void setSignInFailures(int failures, double when);
    struct Impl;
    explicit Records(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

struct MergeResult {
    int trainees = 0;  ///< of the source
    int copied = 0;    ///< trials written
    int present = 0;   ///< trials the target had already (by id): skipped
    int queued = 0;    ///< trials that went to the target's outbox
};

/// Copies every trainee of `from` (by name) and all their trials (steps, events, questionnaire,
/// stored input) into `into`, keeping each trial's id, number, session and times; a trial
/// `into` has already is skipped, so that merging twice stores once. Trainer accounts are not
/// copied. Merges the shards of an experiment (`experiment --shard K/N`) into one database.
MergeResult mergeRecords(Records& from, Records& into);

/// "SCENE/TASK/METHOD/NUMBER": a trial's place in a trainee's plan.
std::string trialKey(const std::string& scene, const std::string& task, const std::string& method,
                     int trialNumber);

/// A new random UUID (version 4), lower case.
std::string newUuid();
/// Now, ISO 8601 UTC with milliseconds ("2026-12-14T02:30:00.123Z").
std::string utcNow();

}  // namespace handson::records
