#pragma once
// Sending statements to a learning record store (issue 17): HTTP(S) POST to its "statements"
// resource with the xAPI version header and Basic authentication, through an offline queue
// that is the records' outbox again: a local SQLite file where statements wait until the LRS
// takes them, sent before the next trial and when the program starts, so that none is lost
// while the LRS is away. The LRS stores a statement once whatever the times it is sent (the
// ids are the trial's: Statements.h), and the queue remembers which trials each LRS has taken
// all of. A statement the LRS refuses (400, 409) leaves the queue for the refused list with
// the LRS's message; a refused key (401, 403) or an LRS out of reach leaves everything queued.
// The key and secret are never logged, printed or written anywhere but the request.

#include <handson/xapi/Statements.h>

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace handson::xapi {

struct LrsConfig {
    /// the LRS's xAPI endpoint, e.g. "https://lrs.example.com/data/xAPI/" (statements are
    /// POSTed to ENDPOINT/statements); empty: no LRS
    std::string endpoint;
    std::string key, secret;  ///< Basic authentication
    double timeoutS = 10.0;   ///< a whole request
    /// HTTPS: a PEM file of the certificate authorities to trust for the LRS (a company's own
    /// CA); empty: the system's. The certificate and its host name are always checked: no
    /// option turns that off.
    std::string caFile;
    ActorOptions actor;
};

/// The configuration from the environment: HANDSON_XAPI_URL, HANDSON_XAPI_KEY,
/// HANDSON_XAPI_SECRET, HANDSON_XAPI_CA_FILE, HANDSON_XAPI_ACTOR ("account" or "mbox"),
/// HANDSON_XAPI_HOME_PAGE, HANDSON_XAPI_PSEUDONYMISE ("1"). Values already in `base` are kept where
/// the variable is not set.
LrsConfig lrsConfigFromEnvironment(LrsConfig base = {});

/// The endpoint without a user or password in it (what may be shown).
std::string redactedEndpoint(const std::string& endpoint);

/// One HTTP exchange with the LRS.
struct LrsReply {
    long status = 0;    ///< HTTP status; 0: no answer (what `error` says)
    std::string body;   ///< the LRS's answer
    std::string error;  ///< transport problem (connection refused, timeout), when status is 0
    /// what the LRS said of a refusal: its "message", or its warnings joined, or the body
    std::string message() const;
};

class LrsClient {
  public:
    /// `cancel`, when given, ends a request in flight (an error "cancelled") once it is set:
    /// what lets a program close while an LRS hangs.
    explicit LrsClient(LrsConfig config, const std::atomic<bool>* cancel = nullptr);
    /// POSTs a JSON array of statements to ENDPOINT/statements.
    LrsReply postStatements(const std::string& jsonArray) const;
    /// GETs ENDPOINT/statements with this query ("statementId=..."; "" for the first page).
    LrsReply getStatements(const std::string& query) const;
    const LrsConfig& config() const { return config_; }

  private:
    LrsReply request(const std::string& method, const std::string& url,
                     const std::string* body) const;
    LrsConfig config_;
    const std::atomic<bool>* cancel_ = nullptr;
};

struct QueueStatus {
    int waiting = 0;  ///< statements queued for the LRS
    int refused = 0;  ///< statements the LRS refused (kept with its message)
    int trialsSent = 0;
    std::string lastError;  ///< the last flush's problem ("" when it sent all)
};

struct FlushResult {
    int sent = 0;       ///< statements the LRS took now
    int refused = 0;    ///< statements it refused now
    int waiting = 0;    ///< still queued
    std::string error;  ///< why some wait (the LRS out of reach, the key refused), or ""
    std::vector<std::string> refusals;  ///< "statement ID (trial T): the LRS's message"
};

/// The offline queue: a SQLite file (created on first use).
class StatementQueue {
  public:
    /// Opens (creates) the queue at `path`. Throws std::runtime_error naming the file.
    explicit StatementQueue(const std::string& path);
    ~StatementQueue();
    StatementQueue(const StatementQueue&) = delete;
    StatementQueue& operator=(const StatementQueue&) = delete;

    /// Queues the statements of a trial for `endpoint`, unless that LRS has taken all of them
    /// already (then false). Statements already queued are not queued twice.
    bool enqueue(const std::string& endpoint, const std::string& trialId,
                 const std::vector<nlohmann::json>& statements);
    /// Sends what waits for the client's endpoint, oldest first, in batches; stops at the first
    /// batch the LRS does not answer or whose key it refuses.
    FlushResult flush(const LrsClient& client);
    /// Whether that LRS has taken every statement of the trial.
    bool sent(const std::string& endpoint, const std::string& trialId) const;
    QueueStatus status(const std::string& endpoint) const;
    const std::string& path() const { return path_; }

  private:
    std::string path_;
    std::string connection_;
};

/// Where the queue of a records database lives: beside a SQLite file ("FILE.xapi-queue"), or
/// in the user's data folder for a server (one per server and database).
std::string defaultQueuePath(const std::string& databaseUrl);

/// What the program does after each trial and on start: queue the trial's statements (when
/// given) and send what waits. Holds no secret in anything it returns.
class XapiSink {
  public:
    XapiSink(LrsConfig config, const std::string& queuePath,
             const std::atomic<bool>* cancel = nullptr);
    /// Builds the trial's statements (scene names from `scene` when given) and queues them;
    /// then flushes. A trial that cannot become statements (StatementError) is returned as an
    /// error in the result and nothing is queued for it.
    FlushResult send(const records::TrialRecord& trial, const records::Trainee& trainee,
                     const std::string& pseudonym, const SceneDescription* scene);
    FlushResult flush();
    QueueStatus status() const;
    const LrsConfig& config() const { return client_.config(); }

  private:
    LrsClient client_;
    StatementQueue queue_;
};

}  // namespace handson::xapi
