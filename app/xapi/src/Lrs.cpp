#include <handson/records/Database.h>
#include <handson/xapi/Lrs.h>

#include <QCryptographicHash>
#include <QDir>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QStandardPaths>
#include <QVariant>

#include <curl/curl.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <mutex>

namespace handson::xapi {
namespace {

using nlohmann::json;

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

std::string env(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::string(v) : std::string();
}

std::string statementsUrl(const std::string& endpoint) {
    std::string url = endpoint;
    if (!url.empty() && url.back() != '/') url += '/';
    return url + "statements";
}

int progress(void* cancel, curl_off_t, curl_off_t, curl_off_t, curl_off_t) {
    const auto* flag = static_cast<const std::atomic<bool>*>(cancel);
    return flag && flag->load() ? 1 : 0;  // non-zero aborts the transfer
}

/// What a failed exchange says, with what to do where the cause is the LRS's certificate.
std::string transportError(CURLcode rc, const char* errors, const LrsConfig& config) {
    const std::string lrs = redactedEndpoint(config.endpoint);
    const std::string detail = errors[0] ? errors : curl_easy_strerror(rc);
    switch (rc) {
        case CURLE_PEER_FAILED_VERIFICATION:
            return "the LRS at " + lrs + " was refused: its certificate is not one to trust (" +
                   detail + "). " +
                   (config.caFile.empty()
                        ? "If the LRS uses its organisation's own certificate authority, give "
                          "that authority's certificate (the certificate authority file, or "
                          "$HANDSON_XAPI_CA_FILE)."
                        : "It is not signed by " + config.caFile + " for this host name.");
        case CURLE_SSL_CACERT_BADFILE:
            return "the certificate authority file " + config.caFile + " cannot be read (" +
                   detail + ")";
        case CURLE_SSL_CONNECT_ERROR:
            return "no secure connection to the LRS at " + lrs + ": " + detail;
        case CURLE_ABORTED_BY_CALLBACK:
            return "cancelled";
        default:
            return "the LRS at " + lrs + " did not answer: " + detail;
    }
}

std::size_t collect(char* data, std::size_t size, std::size_t n, void* out) {
    static_cast<std::string*>(out)->append(data, size * n);
    return size * n;
}

// statements in a POST: small enough for any LRS's body limit
constexpr int kBatch = 50;

}  // namespace

LrsConfig lrsConfigFromEnvironment(LrsConfig base) {
    if (const std::string v = env("HANDSON_XAPI_URL"); !v.empty()) base.endpoint = v;
    if (const std::string v = env("HANDSON_XAPI_KEY"); !v.empty()) base.key = v;
    if (const std::string v = env("HANDSON_XAPI_SECRET"); !v.empty()) base.secret = v;
    if (const std::string v = env("HANDSON_XAPI_CA_FILE"); !v.empty()) base.caFile = v;
    if (const std::string v = env("HANDSON_XAPI_ACTOR"); !v.empty())
        base.actor.kind = v == "mbox" ? ActorOptions::Kind::Mbox : ActorOptions::Kind::Account;
    if (const std::string v = env("HANDSON_XAPI_HOME_PAGE"); !v.empty()) base.actor.homePage = v;
    if (const std::string v = env("HANDSON_XAPI_PSEUDONYMISE"); !v.empty())
        base.actor.pseudonymise = v == "1" || v == "true" || v == "yes";
    return base;
}

std::string redactedEndpoint(const std::string& endpoint) {
    return records::redactSecrets(endpoint);
}

std::string LrsReply::message() const {
    if (status == 0) return error;
    try {
        const json j = json::parse(body);
        if (j.is_object()) {
            std::string out;
            if (j.contains("message") && j["message"].is_string()) out = j["message"];
            if (j.contains("warnings") && j["warnings"].is_array()) {
                for (const auto& w : j["warnings"]) {
                    if (!out.empty()) out += "; ";
                    out += w.is_string() ? w.get<std::string>() : w.dump();
                }
            }
            if (!out.empty()) return out;
        }
    } catch (const json::exception&) {
    }
    return body.empty() ? "HTTP " + std::to_string(status) : body.substr(0, 500);
}

LrsClient::LrsClient(LrsConfig config, const std::atomic<bool>* cancel)
    : config_(std::move(config)), cancel_(cancel) {
    static std::once_flag once;
    std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

LrsReply LrsClient::request(const std::string& method, const std::string& url,
                            const std::string* body) const {
    LrsReply reply;
    CURL* curl = curl_easy_init();
    if (!curl) {
        reply.error = "cannot start an HTTP request";
        return reply;
    }
    curl_slist* headers = nullptr;
    headers = curl_slist_append(headers,
                                (std::string("X-Experience-API-Version: ") + kXapiVersion).c_str());
    headers = curl_slist_append(headers, "Content-Type: application/json; charset=utf-8");
    headers = curl_slist_append(headers, "Accept: application/json");
    char errors[CURL_ERROR_SIZE] = {0};
    curl_easy_setopt(curl, CURLOPT_URL, url.c_str());
    curl_easy_setopt(curl, CURLOPT_HTTPHEADER, headers);
    curl_easy_setopt(curl, CURLOPT_HTTPAUTH, static_cast<long>(CURLAUTH_BASIC));
    curl_easy_setopt(curl, CURLOPT_USERNAME, config_.key.c_str());
    curl_easy_setopt(curl, CURLOPT_PASSWORD, config_.secret.c_str());
    curl_easy_setopt(curl, CURLOPT_TIMEOUT_MS, static_cast<long>(config_.timeoutS * 1000.0));
    curl_easy_setopt(curl, CURLOPT_CONNECTTIMEOUT_MS,
                     static_cast<long>(std::min(config_.timeoutS, 5.0) * 1000.0));
    curl_easy_setopt(curl, CURLOPT_NOSIGNAL, 1L);
    curl_easy_setopt(curl, CURLOPT_ERRORBUFFER, errors);
    curl_easy_setopt(curl, CURLOPT_WRITEFUNCTION, collect);
    curl_easy_setopt(curl, CURLOPT_WRITEDATA, &reply.body);
    curl_easy_setopt(curl, CURLOPT_PROTOCOLS_STR, "http,https");
    // the certificate and its host name are checked (libcurl's defaults, stated)
    curl_easy_setopt(curl, CURLOPT_SSL_VERIFYPEER, 1L);
    curl_easy_setopt(curl, CURLOPT_SSL_VERIFYHOST, 2L);
    if (!config_.caFile.empty()) curl_easy_setopt(curl, CURLOPT_CAINFO, config_.caFile.c_str());
    if (cancel_) {
        curl_easy_setopt(curl, CURLOPT_NOPROGRESS, 0L);
        curl_easy_setopt(curl, CURLOPT_XFERINFOFUNCTION, progress);
        curl_easy_setopt(curl, CURLOPT_XFERINFODATA, const_cast<std::atomic<bool>*>(cancel_));
    }
    if (method == "POST") {
        curl_easy_setopt(curl, CURLOPT_POST, 1L);
        curl_easy_setopt(curl, CURLOPT_POSTFIELDS, body->data());
        curl_easy_setopt(curl, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(body->size()));
    }
    const CURLcode rc = curl_easy_perform(curl);
    if (rc == CURLE_OK) {
        curl_easy_getinfo(curl, CURLINFO_RESPONSE_CODE, &reply.status);
    } else {
        reply.error = transportError(rc, errors, config_);
    }
    curl_slist_free_all(headers);
    curl_easy_cleanup(curl);
    return reply;
}

LrsReply LrsClient::postStatements(const std::string& jsonArray) const {
    return request("POST", statementsUrl(config_.endpoint), &jsonArray);
}

LrsReply LrsClient::getStatements(const std::string& query) const {
    const std::string url = statementsUrl(config_.endpoint) + (query.empty() ? "" : "?" + query);
    return request("GET", url, nullptr);
}

// --- the queue --------------------------------------------------------------------------------

StatementQueue::StatementQueue(const std::string& path) : path_(path) {
    static std::atomic<int> count{0};
    connection_ = "xapi-queue-" + std::to_string(++count);
    const QFileInfo info(q(path));
    if (!QDir().mkpath(info.absolutePath()))
        throw std::runtime_error("xAPI queue: cannot create the folder of " + path);
    QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", q(connection_));
    db.setDatabaseName(q(path));
    if (!db.open())
        throw std::runtime_error("xAPI queue " + path + ": " + db.lastError().text().toStdString());
    for (const char* sql :
         {"PRAGMA journal_mode=WAL", "PRAGMA synchronous=FULL",
          "CREATE TABLE IF NOT EXISTS queued (statement_id TEXT NOT NULL, endpoint TEXT NOT NULL, "
          "trial_id TEXT NOT NULL, seq INTEGER NOT NULL, body TEXT NOT NULL, queued_at TEXT NOT "
          "NULL, attempts INTEGER NOT NULL DEFAULT 0, last_error TEXT, PRIMARY KEY (endpoint, "
          "statement_id))",
          "CREATE TABLE IF NOT EXISTS refused (statement_id TEXT NOT NULL, endpoint TEXT NOT NULL, "
          "trial_id TEXT NOT NULL, body TEXT NOT NULL, refused_at TEXT NOT NULL, message TEXT NOT "
          "NULL, PRIMARY KEY (endpoint, statement_id))",
          "CREATE TABLE IF NOT EXISTS sent (endpoint TEXT NOT NULL, trial_id TEXT NOT NULL, "
          "sent_at TEXT NOT NULL, PRIMARY KEY (endpoint, trial_id))",
          "CREATE TABLE IF NOT EXISTS state (endpoint TEXT PRIMARY KEY, last_error TEXT)"}) {
        QSqlQuery query(db);
        if (!query.exec(sql))
            throw std::runtime_error("xAPI queue " + path + ": " +
                                     query.lastError().text().toStdString());
    }
}

StatementQueue::~StatementQueue() {
    { QSqlDatabase::database(q(connection_), false).close(); }
    QSqlDatabase::removeDatabase(q(connection_));
}

namespace {

QSqlQuery run(const std::string& connection, const std::string& path, const char* sql,
              const std::vector<QVariant>& values = {}) {
    QSqlQuery query(QSqlDatabase::database(q(connection)));
    query.prepare(sql);
    for (const QVariant& v : values)
        query.addBindValue(v);
    if (!query.exec())
        throw std::runtime_error("xAPI queue " + path + ": " +
                                 query.lastError().text().toStdString());
    return query;
}

}  // namespace

bool StatementQueue::enqueue(const std::string& endpoint, const std::string& trialId,
                             const std::vector<json>& statements) {
    if (sent(endpoint, trialId)) return false;
    QSqlDatabase db = QSqlDatabase::database(q(connection_));
    db.transaction();
    try {
        const std::string now = records::utcNow();
        int seq = 0;
        for (const json& s : statements) {
            run(connection_, path_,
                "INSERT OR IGNORE INTO queued (statement_id, endpoint, trial_id, seq, body, "
                "queued_at) VALUES (?, ?, ?, ?, ?, ?)",
                {q(s.at("id").get<std::string>()), q(endpoint), q(trialId), seq++, q(s.dump()),
                 q(now)});
        }
    } catch (...) {
        db.rollback();
        throw;
    }
    if (!db.commit())
        throw std::runtime_error("xAPI queue " + path_ + ": " +
                                 db.lastError().text().toStdString());
    return true;
}

bool StatementQueue::sent(const std::string& endpoint, const std::string& trialId) const {
    QSqlQuery r = run(connection_, path_, "SELECT 1 FROM sent WHERE endpoint = ? AND trial_id = ?",
                      {q(endpoint), q(trialId)});
    return r.next();
}

FlushResult StatementQueue::flush(const LrsClient& client) {
    FlushResult out;
    const std::string endpoint = client.config().endpoint;
    const auto setError = [&](const std::string& error) {
        run(connection_, path_, "INSERT OR REPLACE INTO state (endpoint, last_error) VALUES (?, ?)",
            {q(endpoint), q(error)});
    };
    struct Item {
        std::string id, trial, body;
    };
    // the trials whose last statement left the queue: the LRS has them all
    const auto markSent = [&](const std::vector<Item>& items) {
        std::vector<std::string> trials;
        for (const Item& i : items) {
            if (std::find(trials.begin(), trials.end(), i.trial) == trials.end())
                trials.push_back(i.trial);
        }
        for (const std::string& t : trials) {
            QSqlQuery left = run(connection_, path_,
                                 "SELECT COUNT(*) FROM queued WHERE endpoint = ? AND trial_id = ?",
                                 {q(endpoint), q(t)});
            left.next();
            if (left.value(0).toInt() == 0) {
                run(connection_, path_,
                    "INSERT OR IGNORE INTO sent (endpoint, trial_id, sent_at) VALUES (?, ?, ?)",
                    {q(endpoint), q(t), q(records::utcNow())});
            }
        }
    };
    const auto remove = [&](const Item& i) {
        run(connection_, path_, "DELETE FROM queued WHERE endpoint = ? AND statement_id = ?",
            {q(endpoint), q(i.id)});
    };
    // a batch the LRS answered 2xx: stored (a statement it had already, with the same id and
    // content, it stores once: 200 or 204 all the same)
    const auto post = [&](const std::vector<Item>& batch) {
        std::string body = "[";
        for (std::size_t k = 0; k < batch.size(); ++k)
            body += (k ? "," : "") + batch[k].body;
        body += "]";
        return client.postStatements(body);
    };
    bool stop = false;
    while (!stop) {
        std::vector<Item> batch;
        QSqlQuery r = run(connection_, path_,
                          "SELECT statement_id, trial_id, body FROM queued WHERE endpoint = ? "
                          "ORDER BY queued_at, trial_id, seq LIMIT ?",
                          {q(endpoint), kBatch});
        while (r.next())
            batch.push_back({r.value(0).toString().toStdString(),
                             r.value(1).toString().toStdString(),
                             r.value(2).toString().toStdString()});
        if (batch.empty()) break;
        const LrsReply reply = post(batch);
        if (reply.status >= 200 && reply.status < 300) {
            for (const Item& i : batch)
                remove(i);
            markSent(batch);
            out.sent += static_cast<int>(batch.size());
            continue;
        }
        if (reply.status == 400 || reply.status == 409 || reply.status == 413) {
            // something in the batch is refused: one at a time, to keep what the LRS takes
            for (const Item& i : batch) {
                const LrsReply one = post({i});
                if (one.status >= 200 && one.status < 300) {
                    remove(i);
                    ++out.sent;
                } else if (one.status == 400 || one.status == 409 || one.status == 413) {
                    run(connection_, path_,
                        "INSERT OR REPLACE INTO refused (statement_id, endpoint, trial_id, body, "
                        "refused_at, message) VALUES (?, ?, ?, ?, ?, ?)",
                        {q(i.id), q(endpoint), q(i.trial), q(i.body), q(records::utcNow()),
                         q("HTTP " + std::to_string(one.status) + ": " + one.message())});
                    remove(i);
                    ++out.refused;
                    out.refusals.push_back("statement " + i.id + " (trial " + i.trial +
                                           "): the LRS refused it (HTTP " +
                                           std::to_string(one.status) + "): " + one.message());
                } else {
                    out.error = one.status == 0
                                    ? one.message()
                                    : "the LRS answered HTTP " + std::to_string(one.status) + ": " +
                                          one.message();
                    stop = true;
                    break;
                }
            }
            markSent(batch);
            continue;
        }
        if (reply.status == 401 || reply.status == 403) {
            out.error = "the LRS refused the key (HTTP " + std::to_string(reply.status) +
                        "): " + reply.message();
        } else if (reply.status == 0) {
            out.error = reply.message();
        } else {
            out.error =
                "the LRS answered HTTP " + std::to_string(reply.status) + ": " + reply.message();
        }
        for (const Item& i : batch) {
            run(connection_, path_,
                "UPDATE queued SET attempts = attempts + 1, last_error = ? WHERE endpoint = ? AND "
                "statement_id = ?",
                {q(out.error), q(endpoint), q(i.id)});
        }
        stop = true;
    }
    setError(out.error);
    out.waiting = status(endpoint).waiting;
    return out;
}

QueueStatus StatementQueue::status(const std::string& endpoint) const {
    QueueStatus s;
    const auto count = [&](const char* sql) {
        QSqlQuery r = run(connection_, path_, sql, {q(endpoint)});
        return r.next() ? r.value(0).toInt() : 0;
    };
    s.waiting = count("SELECT COUNT(*) FROM queued WHERE endpoint = ?");
    s.refused = count("SELECT COUNT(*) FROM refused WHERE endpoint = ?");
    s.trialsSent = count("SELECT COUNT(*) FROM sent WHERE endpoint = ?");
    QSqlQuery r =
        run(connection_, path_, "SELECT last_error FROM state WHERE endpoint = ?", {q(endpoint)});
    if (r.next()) s.lastError = r.value(0).toString().toStdString();
    return s;
}

std::string defaultQueuePath(const std::string& databaseUrl) {
    const records::DatabaseUrl url = records::parseDatabaseUrl(databaseUrl);
    if (url.kind == records::DatabaseUrl::Kind::Sqlite) return url.path + ".xapi-queue";
    const QByteArray key = QCryptographicHash::hash(QByteArray::fromStdString(url.redacted()),
                                                    QCryptographicHash::Sha256);
    return QDir(QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation))
        .filePath("HandsOn/xapi-queue-" + QString::fromLatin1(key.toHex().left(12)) + ".sqlite")
        .toStdString();
}

// --- the sink -----------------------------------------------------------------------------------

XapiSink::XapiSink(LrsConfig config, const std::string& queuePath, const std::atomic<bool>* cancel)
    : client_(std::move(config), cancel), queue_(queuePath) {}

FlushResult XapiSink::send(const records::TrialRecord& trial, const records::Trainee& trainee,
                           const std::string& pseudonym, const SceneDescription* scene) {
    StatementInput in;
    in.trial = &trial;
    in.trainee = trainee;
    in.pseudonym = pseudonym;
    if (scene) in.names = taskNames(*scene, trial.task);
    std::vector<json> statements;
    try {
        statements = trialStatements(in, client_.config().actor);
    } catch (const StatementError& e) {
        FlushResult r = flush();
        r.refusals.push_back(e.what());
        return r;
    }
    queue_.enqueue(client_.config().endpoint, trial.id, statements);
    return flush();
}

FlushResult XapiSink::flush() {
    return queue_.flush(client_);
}

QueueStatus XapiSink::status() const {
    return queue_.status(client_.config().endpoint);
}

}  // namespace handson::xapi
