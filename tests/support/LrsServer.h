#pragma once
// A real learning record store for the xAPI tests: Learning Locker's statements service
// (xapi-statements 5.0.1, from tests/lrs/node_modules: scripts/setup-debian.sh installs it with
// npm ci) in memory, on a free loopback port, its keys checked for real by the client-info stub
// (tests/lrs/auth-stub.js, AUTH_REPO=fetch). Started by the test, stopped by its process id.

#include "Files.h"
#include "Ports.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <handson/xapi/Lrs.h>

namespace handson::test {

class LrsServer {
  public:
    static constexpr const char* kKey = "handson-key";
    static constexpr const char* kSecret = "s3cret-Ω-not-for-logs";

    explicit LrsServer(std::filesystem::path work) : work_(std::move(work)) {
        const std::filesystem::path lrs(HANDSON_LRS_DIR);
        if (!std::filesystem::exists(lrs / "node_modules" / "xapi-statements"))
            throw std::runtime_error(
                "the tests' LRS is not installed: run scripts/setup-debian.sh (npm ci in " +
                lrs.string() + ")");
        authPort_ = freeLoopbackPort();
        port_ = freeLoopbackPort();
        std::filesystem::create_directories(work_ / "lrs-storage");
        auth_ = spawn(
            {"node", (lrs / "auth-stub.js").string(), std::to_string(authPort_), kKey, kSecret}, {},
            work_ / "auth.log");
        start();
    }
    ~LrsServer() {
        halt(tls_);
        stop();
        halt(auth_);
    }
    LrsServer(const LrsServer&) = delete;
    LrsServer& operator=(const LrsServer&) = delete;

    /// The xAPI endpoint ("http://127.0.0.1:PORT/xAPI/").
    std::string endpoint() const { return "http://127.0.0.1:" + std::to_string(port_) + "/xAPI/"; }
    xapi::LrsConfig config(const std::string& secret = kSecret) const {
        xapi::LrsConfig c;
        c.endpoint = endpoint();
        c.key = kKey;
        c.secret = secret;
        c.timeoutS = 5.0;
        return c;
    }
    pid_t pid() const { return lrs_; }

    /// Starts the LRS (again, on the same port, empty: it keeps its statements in memory) and
    /// waits until it answers.
    void start() {
        const std::filesystem::path lrs(HANDSON_LRS_DIR);
        lrs_ = spawn({"node", (lrs / "node_modules/xapi-statements/dist/index.js").string()},
                     {"MODELS_REPO=memory", "EVENTS_REPO=test", "STORAGE_REPO=local",
                      "FS_LOCAL_STORAGE_DIR=" + (work_ / "lrs-storage").string(),
                      "EXPRESS_MORGAN_DIRECTORY=" + (work_ / "lrs-storage").string(),
                      "EXPRESS_PORT=" + std::to_string(port_), "AUTH_REPO=fetch",
                      "LL_CLIENT_INFO_ENDPOINT=http://127.0.0.1:" + std::to_string(authPort_) + "/",
                      "WINSTON_CONSOLE_LEVEL=warning"},
                     work_ / "lrs.log");
        const xapi::LrsClient client(config());
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(40);
        while (std::chrono::steady_clock::now() < until) {
            if (client.getStatements("limit=1").status == 200) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(150));
        }
        throw std::runtime_error("the LRS did not start within 40 s (see " +
                                 (work_ / "lrs.log").string() + ")");
    }
    /// Stops the LRS by its process id.
    void stop() { halt(lrs_); }

    /// The same LRS behind TLS (tests/lrs/tls-proxy.js) with this certificate and key, on a
    /// port of its own: its endpoint "https://HOST:PORT/xAPI/". Waits until it listens.
    std::string startTls(const std::filesystem::path& cert, const std::filesystem::path& key,
                         const std::string& host = "127.0.0.1") {
        halt(tls_);
        const std::filesystem::path lrs(HANDSON_LRS_DIR);
        tlsPort_ = freeLoopbackPort();
        tls_ = spawn({"node", (lrs / "tls-proxy.js").string(), std::to_string(tlsPort_),
                      cert.string(), key.string(), std::to_string(port_)},
                     {}, work_ / "tls.log");
        const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (std::chrono::steady_clock::now() < until) {
            if (test::slurp(work_ / "tls.log").find("tls proxy on " + std::to_string(tlsPort_)) !=
                std::string::npos)
                return "https://" + host + ":" + std::to_string(tlsPort_) + "/xAPI/";
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        throw std::runtime_error("the LRS's TLS proxy did not start (see " +
                                 (work_ / "tls.log").string() + ")");
    }

  private:
    static pid_t spawn(const std::vector<std::string>& argv, const std::vector<std::string>& env,
                       const std::filesystem::path& log) {
        const pid_t pid = ::fork();
        if (pid < 0) throw std::runtime_error("fork failed");
        if (pid == 0) {
            ::setpgid(0, 0);
            FILE* out = std::fopen(log.c_str(), "a");
            if (out) {
                ::dup2(::fileno(out), STDOUT_FILENO);
                ::dup2(::fileno(out), STDERR_FILENO);
            }
            for (const std::string& e : env)
                ::putenv(const_cast<char*>(e.c_str()));
            std::vector<char*> args;
            for (const std::string& a : argv)
                args.push_back(const_cast<char*>(a.c_str()));
            args.push_back(nullptr);
            ::execvp(args[0], args.data());
            ::_exit(127);
        }
        return pid;
    }
    static void halt(pid_t& pid) {
        if (pid <= 0) return;
        ::kill(pid, SIGKILL);
        int status = 0;
        ::waitpid(pid, &status, 0);
        pid = -1;
    }
    std::filesystem::path work_;
    int port_ = 0, authPort_ = 0, tlsPort_ = 0;
    pid_t lrs_ = -1, auth_ = -1, tls_ = -1;
};

}  // namespace handson::test
