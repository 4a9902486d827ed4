#pragma once
// Where the records live: a SQLite file (the default, one per workstation) or a PostgreSQL
// server (a training centre's workstations reporting to one place), given as a URL.

#include <stdexcept>
#include <string>

namespace handson::records {

/// A failure of the records database. The message names the database by its redacted URL and
/// never carries a password.
class DatabaseError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct DatabaseUrl {
    enum class Kind { Sqlite, Postgres };
    Kind kind = Kind::Sqlite;
    std::string path;  ///< SQLite: the file
    std::string host = "127.0.0.1", user, password, database;
    int port = 5432;
    std::string options;  ///< PostgreSQL: "key=value;..." connect options from the query part

    /// The URL with the password replaced by "***": the only form that logs and errors show.
    std::string redacted() const;
};

/// Parses "sqlite:PATH", "sqlite:///ABSOLUTE/PATH", a bare file path, or
/// "postgresql://USER[:PASSWORD]@HOST[:PORT]/DATABASE[?connect_timeout=N]" ("postgres://" too;
/// user and password percent-decoded). Throws DatabaseError naming what is wrong (without the
/// password).
DatabaseUrl parseDatabaseUrl(const std::string& url);

/// `text` (a command line, a message) with the secret of every URL in it replaced by "***":
/// "SCHEME://USER:PASSWORD@" and "password=..." query options. What reports, logs and errors
/// write in place of anything a user typed.
std::string redactSecrets(const std::string& text);

/// $HANDSON_DB, else a SQLite file in the user's data folder
/// (~/.local/share/HandsOn/handson.sqlite on Linux).
std::string defaultDatabaseUrl();

}  // namespace handson::records
