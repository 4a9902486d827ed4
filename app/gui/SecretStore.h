#pragma once
// Secrets kept in the system keyring (issue 37): the LRS's secret and the records server's
// password, never in the settings file. Through QtKeychain (Debian's qtkeychain-qt5-dev): the
// Secret Service (GNOME Keyring, KeePassXC) or KWallet on Linux, the Keychain on macOS, the
// Credential Store on Windows. QtKeychain's plain-text fallback is never turned on. Where no
// keyring answers, a secret is kept in memory until the program closes, and the caller is told
// so (the window says it).

#include <QString>

namespace handson::gui::secrets {

struct Outcome {
    bool ok = false;     ///< the keyring did it
    bool found = false;  ///< read: there was a secret (in the keyring or, without one, in memory)
    QString value;       ///< read: the secret
    QString error;       ///< why the keyring did not (no keyring, locked, refused)
};

/// The secret kept under `key` ("xapi/secret", "database/URL").
Outcome read(const QString& key);
/// Keeps `value` under `key` (an empty value removes it). Without a keyring: in memory only,
/// with ok false and the reason.
Outcome write(const QString& key, const QString& value);

}  // namespace handson::gui::secrets
