#include <handson/records/Database.h>

#include <QByteArray>
#include <QDir>
#include <QStandardPaths>
#include <QString>
#include <QUrl>
#include <QUrlQuery>

#include <cctype>
#include <cstdlib>
#include <cstring>

namespace handson::records {

std::string DatabaseUrl::redacted() const {
    if (kind == Kind::Sqlite) return "sqlite:" + path;
    std::string out = "postgresql://";
    if (!user.empty()) {
        out += QString::fromStdString(user).toUtf8().toPercentEncoding().toStdString();
        if (!password.empty()) out += ":***";
        out += "@";
    }
    out += host + ":" + std::to_string(port) + "/" + database;
    return out;
}

std::string redactSecrets(const std::string& text) {
    const auto stop = [](char c) {
        return c == '/' || c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\'' || c == '"';
    };
    std::string out = text;
    // SCHEME://USER:PASSWORD@ -> SCHEME://USER:***@ (up to the last '@' before the path: a
    // password may hold a raw '@')
    for (std::size_t at = out.find("://"); at != std::string::npos; at = out.find("://", at + 3)) {
        const std::size_t begin = at + 3;
        std::size_t end = begin;
        while (end < out.size() && !stop(out[end]))
            ++end;
        const std::size_t atSign = out.rfind('@', end == 0 ? 0 : end - 1);
        if (atSign == std::string::npos || atSign < begin) continue;
        const std::size_t colon = out.find(':', begin);
        if (colon == std::string::npos || colon > atSign) continue;
        out.replace(colon + 1, atSign - colon - 1, "***");
        at = colon;
    }
    // password=... (and its kin) in a query or a key=value list
    std::string lower = out;
    for (char& c : lower)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* key : {"password=", "passwd=", "pwd=", "secret="}) {
        const std::size_t n = std::strlen(key);
        for (std::size_t at = lower.find(key); at != std::string::npos;
             at = lower.find(key, at + n)) {
            if (at > 0 && std::isalnum(static_cast<unsigned char>(lower[at - 1]))) continue;
            std::size_t end = at + n;
            while (end < out.size() && out[end] != '&' && out[end] != ';' && !stop(out[end]) &&
                   out[end] != '/')
                ++end;
            out.replace(at + n, end - at - n, "***");
            lower.replace(at + n, end - at - n, "***");
        }
    }
    return out;
}

DatabaseUrl parseDatabaseUrl(const std::string& text) {
    DatabaseUrl u;
    auto starts = [&](const char* p) { return text.rfind(p, 0) == 0; };
    if (text.empty()) throw DatabaseError("database URL is empty");
    if (starts("postgresql://") || starts("postgres://")) {
        const QUrl url(QString::fromStdString(text), QUrl::StrictMode);
        if (!url.isValid()) {
            // QUrl's message may quote the whole URL, password and all: say only where
            throw DatabaseError(
                "database URL postgresql://...: not a valid URL (expected "
                "postgresql://USER[:PASSWORD]@HOST[:PORT]/DATABASE)");
        }
        u.kind = DatabaseUrl::Kind::Postgres;
        u.user = url.userName(QUrl::FullyDecoded).toStdString();
        u.password = url.password(QUrl::FullyDecoded).toStdString();
        u.host = url.host().toStdString();
        u.port = url.port(5432);
        QString db = url.path(QUrl::FullyDecoded);
        if (db.startsWith('/')) db.remove(0, 1);
        u.database = db.toStdString();
        if (u.host.empty()) u.host = "127.0.0.1";
        if (u.database.empty())
            throw DatabaseError("database URL " + u.redacted() +
                                ": no database name after the "
                                "host (postgresql://USER@HOST:PORT/DATABASE)");
        const QUrlQuery query(url);
        for (const auto& item : query.queryItems(QUrl::FullyDecoded)) {
            if (item.first != "connect_timeout" && item.first != "sslmode" &&
                item.first != "application_name") {
                throw DatabaseError("database URL " + u.redacted() + ": unknown option '" +
                                    item.first.toStdString() +
                                    "' (connect_timeout, sslmode, application_name)");
            }
            if (!u.options.empty()) u.options += ";";
            u.options += item.first.toStdString() + "=" + item.second.toStdString();
        }
        return u;
    }
    if (starts("sqlite:///")) {
        u.path = text.substr(std::string("sqlite://").size());
    } else if (starts("sqlite:")) {
        u.path = text.substr(std::string("sqlite:").size());
    } else if (text.find("://") != std::string::npos) {
        throw DatabaseError("database URL '" + text.substr(0, text.find("://")) +
                            "://...': unknown kind (sqlite:PATH or postgresql://...)");
    } else {
        u.path = text;
    }
    if (u.path.empty()) throw DatabaseError("database URL sqlite: names no file");
    return u;
}

std::string defaultDatabaseUrl() {
    if (const char* env = std::getenv("HANDSON_DB"); env && *env) return env;
    const QString base = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    return "sqlite:" + QDir(base).filePath("HandsOn/handson.sqlite").toStdString();
}

}  // namespace handson::records
