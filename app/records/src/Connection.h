#pragma once
// One Qt SQL connection of its own name; statements that throw DatabaseError naming the database
// by its redacted URL (never its password). Private to the records library.

#include <handson/records/Database.h>

#include <fcntl.h>
#include <unistd.h>

#include <QDir>
#include <QFileInfo>
#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QString>
#include <QVariant>

#include <string>

#include "QtSupport.h"

namespace handson::records {

/// A Qt SQL connection of this object's own name, with statements that throw DatabaseError
/// (naming the database by its redacted URL, never its password).
class Connection {
  public:
    Connection(DatabaseUrl url, const char* what)
        : url_(std::move(url)), name_(uniqueConnectionName(what)) {}
    ~Connection() {
        {
            QSqlDatabase db = QSqlDatabase::database(name_, false);
            if (db.isValid()) db.close();
        }
        QSqlDatabase::removeDatabase(name_);
    }
    Connection(const Connection&) = delete;
    Connection& operator=(const Connection&) = delete;

    const DatabaseUrl& url() const { return url_; }
    bool sqlite() const { return url_.kind == DatabaseUrl::Kind::Sqlite; }
    QSqlDatabase db() const { return QSqlDatabase::database(name_, false); }

    /// Opens the connection; false (with `error`) when the server cannot be reached. A SQLite
    /// file that cannot be created or is not a database throws.
    bool open(std::string* error) {
        ensureQtApplication();
        QSqlDatabase db = QSqlDatabase::database(name_, false);
        if (!db.isValid()) {
            const char* driver = sqlite() ? "QSQLITE" : "QPSQL";
            if (!QSqlDatabase::isDriverAvailable(driver)) {
                throw DatabaseError(std::string("records database ") + url_.redacted() +
                                    ": the Qt SQL driver " + driver +
                                    " is not installed (Debian: " +
                                    (sqlite() ? "libqt5sql5-sqlite" : "libqt5sql5-psql") + ")");
            }
            db = QSqlDatabase::addDatabase(driver, name_);
            if (sqlite()) {
                db.setDatabaseName(q(url_.path));
                db.setConnectOptions("QSQLITE_BUSY_TIMEOUT=10000");
            } else {
                db.setHostName(q(url_.host));
                db.setPort(url_.port);
                db.setUserName(q(url_.user));
                db.setPassword(q(url_.password));
                db.setDatabaseName(q(url_.database));
                std::string options = url_.options;
                if (options.find("connect_timeout") == std::string::npos)
                    options += std::string(options.empty() ? "" : ";") + "connect_timeout=3";
                db.setConnectOptions(q(options));
            }
        } else {
            db.close();
        }
        if (sqlite()) {
            const QFileInfo info(q(url_.path));
            if (!QDir().mkpath(info.absolutePath()))
                throw DatabaseError("records database " + url_.redacted() +
                                    ": cannot create the folder " +
                                    info.absolutePath().toStdString());
            // trainees' records are personal data: a new file (and the journal files SQLite
            // makes beside it with its mode) is readable by its owner only
            if (!info.exists()) {
                const int fd = ::open(url_.path.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0600);
                if (fd >= 0) ::close(fd);
            }
        }
        if (!db.open()) {
            const std::string why = scrub(db.lastError().text().toStdString());
            if (sqlite())
                throw DatabaseError("records database " + url_.redacted() +
                                    ": cannot open: " + why);
            if (error) *error = why;
            return false;
        }
        if (sqlite()) {
            // WAL: a killed writer never corrupts the file, readers do not block the writer;
            // FULL: a commit that returned is on disk
            QSqlQuery mode = exec("PRAGMA journal_mode=WAL");
            if (!mode.next() || mode.value(0).toString().toLower() != "wal")
                throw DatabaseError("records database " + url_.redacted() +
                                    ": cannot switch to WAL journaling");
            exec("PRAGMA synchronous=FULL");
            exec("PRAGMA foreign_keys=ON");
        } else {
            exec("SET client_min_messages TO WARNING");
        }
        return true;
    }

    bool isOpen() const { return db().isOpen(); }
    void close() {
        QSqlDatabase d = db();
        if (d.isValid()) d.close();
    }

    QSqlQuery exec(const QString& sql, const QVariantList& binds = {}) {
        QSqlDatabase d = db();
        QSqlQuery query(d);
        query.setForwardOnly(true);
        if (binds.isEmpty()) {
            // unprepared: PostgreSQL cannot PREPARE SET, BEGIN or COMMIT
            if (!query.exec(sql)) fail(query, sql);
            return query;
        }
        if (!query.prepare(sql)) fail(query, sql);
        for (const QVariant& v : binds)
            query.addBindValue(v);
        if (!query.exec()) fail(query, sql);
        return query;
    }
    void begin() { exec(sqlite() ? "BEGIN IMMEDIATE" : "BEGIN"); }
    void commit() { exec("COMMIT"); }
    void rollback() noexcept {
        try {
            QSqlQuery query(db());
            query.exec("ROLLBACK");
        } catch (...) {
        }
    }

    /// Removes the password from a driver message, in case a driver ever quotes it.
    std::string scrub(std::string text) const {
        if (!url_.password.empty()) {
            for (std::size_t at; (at = text.find(url_.password)) != std::string::npos;)
                text.replace(at, url_.password.size(), "***");
        }
        while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
            text.pop_back();
        return text;
    }

  private:
    [[noreturn]] void fail(const QSqlQuery& query, const QString& sql) const {
        QString head = sql.simplified();
        if (head.size() > 60) head = head.left(57) + "...";
        throw DatabaseError("records database " + url_.redacted() + ": " +
                            scrub(query.lastError().text().toStdString()) +
                            " (in: " + head.toStdString() + ")");
    }

    DatabaseUrl url_;
    QString name_;
};

}  // namespace handson::records
