#pragma once
// The records schema and its migrations. Private to the records library.

namespace handson::records {

class Connection;

/// Brings the database to version `target` (creating it when empty) and returns the version it
/// has. Each step is one transaction; on PostgreSQL an advisory lock keeps two workstations from
/// migrating at once. A database of a newer version, or one that holds tables but is not a
/// HandsOn database, throws DatabaseError and is left untouched.
int migrate(Connection& db, int target);

}  // namespace handson::records
