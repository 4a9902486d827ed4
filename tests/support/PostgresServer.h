#pragma once
// A real PostgreSQL server for the tests: a fresh cluster (Debian's postgresql-15 binaries)
// in a temporary folder, listening on a free loopback port with a password (SCRAM), run as the
// postgres user when the tests run as root (the server refuses root). Stopped and removed when
// the process's tests end; stop() and start() take it away and bring it back mid-test.

#include <QByteArray>
#include <QDir>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QUrl>

#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

#include "Ports.h"

namespace handson::test {

class PostgresServer {
  public:
    static constexpr const char* kUser = "handson";
    static constexpr const char* kPassword = "pg@s3cr3t-Pw";  ///< '@' tests the URL's decoding

    PostgresServer() {
        bin_ = findBin();
        char tmpl[] = "/tmp/handson-pg-XXXXXX";
        if (!::mkdtemp(tmpl)) throw std::runtime_error("postgres: cannot make a temporary folder");
        root_ = tmpl;
        port_ = freeLoopbackPort();
        const std::string data = root_ + "/data";
        {
            std::ofstream pw(root_ + "/pw");
            pw << kPassword << "\n";
        }
        if (::geteuid() == 0) {
            const passwd* pg = ::getpwnam("postgres");
            if (!pg)
                throw std::runtime_error(
                    "postgres: running as root and there is no postgres "
                    "user (apt-get install postgresql-15)");
            uid_ = static_cast<int>(pg->pw_uid);
            gid_ = static_cast<int>(pg->pw_gid);
            chownAll(root_);
        }
        run({bin_ + "/initdb", "-D", data, "-U", kUser, "--pwfile=" + root_ + "/pw",
             "--auth=scram-sha-256", "-E", "UTF8", "--locale=C.UTF-8", "--no-sync"},
            "initdb");
        start();
    }
    ~PostgresServer() {
        try {
            if (running_)
                run({bin_ + "/pg_ctl", "-D", root_ + "/data", "-m", "immediate", "-w", "stop"},
                    "pg_ctl stop");
        } catch (...) {
        }
        std::filesystem::remove_all(root_);
    }
    PostgresServer(const PostgresServer&) = delete;
    PostgresServer& operator=(const PostgresServer&) = delete;

    /// One server for the rest of this test process, started on first use; main() calls
    /// shutdownShared() before the application object goes.
    static PostgresServer& shared() {
        if (!sharedServer()) sharedServer() = std::make_unique<PostgresServer>();
        return *sharedServer();
    }
    static void shutdownShared() { sharedServer().reset(); }

    int port() const { return port_; }
    std::string url(const std::string& database) const {
        return "postgresql://" + std::string(kUser) + ":" +
               QUrl::toPercentEncoding(kPassword).toStdString() +
               "@127.0.0.1:" + std::to_string(port_) + "/" + database;
    }
    /// A new, empty database; its URL.
    std::string createDatabase() {
        const std::string name = "t" + std::to_string(::getpid()) + "_" + std::to_string(++made_);
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("PGPASSWORD", kPassword);
        runAs(
            {bin_ + "/createdb", "-h", "127.0.0.1", "-p", std::to_string(port_), "-U", kUser, name},
            "createdb", env, false);
        return url(name);
    }

    void start() {
        run({bin_ + "/pg_ctl", "-D", root_ + "/data", "-l", root_ + "/log", "-w", "-t", "60", "-o",
             "-p " + std::to_string(port_) + " -k " + root_ +
                 " -c listen_addresses=127.0.0.1 -c fsync=off -c full_page_writes=off",
             "start"},
            "pg_ctl start");
        running_ = true;
    }
    void stop() {
        run({bin_ + "/pg_ctl", "-D", root_ + "/data", "-m", "fast", "-w", "stop"}, "pg_ctl stop");
        running_ = false;
    }
    std::string log() const {
        std::string text;
        if (FILE* f = std::fopen((root_ + "/log").c_str(), "rb")) {
            char buf[4096];
            std::size_t n;
            while ((n = std::fread(buf, 1, sizeof buf, f)) > 0)
                text.append(buf, n);
            std::fclose(f);
        }
        return text;
    }

  private:
    static std::unique_ptr<PostgresServer>& sharedServer() {
        static std::unique_ptr<PostgresServer> server;
        return server;
    }
    static std::string findBin() {
        if (const char* env = std::getenv("HANDSON_PG_BIN")) return env;
        for (const char* v : {"17", "16", "15", "14", "13"}) {
            const std::string dir = std::string("/usr/lib/postgresql/") + v + "/bin";
            if (std::filesystem::exists(dir + "/initdb")) return dir;
        }
        throw std::runtime_error(
            "postgres: no initdb under /usr/lib/postgresql/*/bin (apt-get "
            "install postgresql-15, or set HANDSON_PG_BIN)");
    }
    void chownAll(const std::string& path) const {
        if (::chown(path.c_str(), static_cast<uid_t>(uid_), static_cast<gid_t>(gid_)) != 0)
            throw std::runtime_error("postgres: cannot hand " + path + " to the postgres user");
        for (const auto& e : std::filesystem::recursive_directory_iterator(path)) {
            if (::chown(e.path().c_str(), static_cast<uid_t>(uid_), static_cast<gid_t>(gid_)) != 0)
                throw std::runtime_error("postgres: cannot hand " + e.path().string() +
                                         " to the postgres user");
        }
    }
    void run(const std::vector<std::string>& argv, const char* what) {
        runAs(argv, what, QProcessEnvironment::systemEnvironment(), true);
    }
    void runAs(std::vector<std::string> argv, const char* what, const QProcessEnvironment& env,
               bool asServerUser) {
        if (asServerUser && uid_ >= 0)
            argv.insert(argv.begin(), {"runuser", "-u", "postgres", "--"});
        QProcess p;
        p.setProcessEnvironment(env);
        p.setProcessChannelMode(QProcess::MergedChannels);
        p.setWorkingDirectory(QString::fromStdString(root_));
        QStringList args;
        for (std::size_t i = 1; i < argv.size(); ++i)
            args << QString::fromStdString(argv[i]);
        p.start(QString::fromStdString(argv[0]), args);
        if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit ||
            p.exitCode() != 0) {
            throw std::runtime_error(std::string("postgres: ") + what +
                                     " failed: " + p.readAll().toStdString() + log());
        }
    }

    std::string bin_, root_;
    int port_ = 0;
    int uid_ = -1, gid_ = -1;
    int made_ = 0;
    bool running_ = false;
};

}  // namespace handson::test
