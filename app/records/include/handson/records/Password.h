#pragma once
// Trainer passwords: PBKDF2-HMAC-SHA256 with a random 16-byte salt, stored as
// "pbkdf2-sha256$ITERATIONS$SALT$HASH" (base64). The password itself is never stored or logged.

#include <string>

namespace handson::records {

std::string hashPassword(const std::string& password, int iterations = 200000);
/// Whether `password` matches `stored` (compared in constant time). A malformed `stored` is
/// simply no match.
bool verifyPassword(const std::string& password, const std::string& stored);
/// PBKDF2 iterations this process has run (hashing and checking), for tests that check that
/// an unknown name costs the same work as a wrong password.
long long passwordWork();

}  // namespace handson::records
