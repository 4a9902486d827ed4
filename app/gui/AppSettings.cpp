#include "AppSettings.h"

#include "SecretStore.h"

#include <handson/scenes/Resources.h>

#include <QSettings>
#include <QUrl>

#include <algorithm>

namespace handson::gui {
namespace {

const QString kLrsSecret = "xapi/secret";

bool isServer(const QUrl& u) {
    return u.scheme().startsWith("postgres");
}

/// A records server's URL without its password, and the password.
QString withoutPassword(const QString& url, QString* password) {
    QUrl u(url, QUrl::StrictMode);
    if (!u.isValid() || !isServer(u) || u.password().isEmpty()) {
        if (password) password->clear();
        return url;
    }
    if (password) *password = u.password(QUrl::FullyDecoded);
    u.setPassword(QString());
    return u.toString();
}

QString databaseKey(const QString& urlWithoutPassword) {
    return "database/" + urlWithoutPassword;
}

/// Writes the database setting: the URL without its password, the password to the keyring.
QString storeDatabase(QSettings& s, const QString& url) {
    QString password;
    const QString bare = withoutPassword(url, &password);
    s.setValue("database", bare);
    if (password.isEmpty()) return {};
    const secrets::Outcome w = secrets::write(databaseKey(bare), password);
    return w.ok ? QString()
                : "the records server's password is kept only until the program closes: " + w.error;
}

}  // namespace

AppSettings AppSettings::load() {
    QSettings s;
    AppSettings a;
    a.geometry = s.value("geometry").toByteArray();
    if (s.contains("windowState")) a.windowState = s.value("windowState").toByteArray();
    a.scene = s.value("scene", a.scene).toString();
    a.task = s.value("task").toString();
    a.method = s.value("method", a.method).toString();
    a.speed = s.value("speed", a.speed).toDouble();
    a.trainee = s.value("trainee").toString();
    a.overlays = s.value("overlays").toString();
    a.camera = std::clamp(s.value("camera", 0).toInt(), 0, 2);
    a.language = s.value("language", a.language).toString();
    a.database = s.value("database").toString();
    QString password;
    const QString bare = withoutPassword(a.database, &password);
    if (!password.isEmpty()) {
        // a password an older version left in the file: to the keyring, out of the file
        const secrets::Outcome w = secrets::write(databaseKey(bare), password);
        if (w.ok)
            s.setValue("database", bare);
        else
            a.secretsNote =
                "the records server's password stays in the settings file in plain "
                "text: " +
                w.error;
    } else if (QUrl u(a.database); isServer(u) && !u.userName().isEmpty()) {
        const secrets::Outcome r = secrets::read(databaseKey(a.database));
        if (r.found) {
            u.setPassword(r.value, QUrl::DecodedMode);
            a.database = u.toString();
        }
        if (!r.ok)
            a.secretsNote = r.found ? "the records server's password is kept only until the "
                                      "program closes: " +
                                          r.error
                                    : "the records server's password cannot be read: " + r.error;
    }
    a.lrsUrl = s.value("xapi/url").toString();
    a.lrsKey = s.value("xapi/key").toString();
    a.lrsCaFile = s.value("xapi/ca-file").toString();
    const QString plain = s.value(kLrsSecret).toString();
    if (!plain.isEmpty()) {
        a.lrsSecret = plain;
        const secrets::Outcome w = secrets::write(kLrsSecret, plain);
        if (w.ok)
            s.remove(kLrsSecret);
        else
            a.secretsNote = "the LRS secret stays in the settings file in plain text: " + w.error;
    } else if (!a.lrsUrl.isEmpty()) {
        const secrets::Outcome r = secrets::read(kLrsSecret);
        a.lrsSecret = r.value;
        if (!r.ok)
            a.secretsNote = r.found ? "the LRS secret is kept only until the program closes (set "
                                      "HANDSON_XAPI_SECRET to give it at each start): " +
                                          r.error
                                    : "the LRS secret cannot be read from the keyring: " + r.error;
    }
    a.lrsActor = s.value("xapi/actor", a.lrsActor).toString();
    a.lrsPseudonymise = s.value("xapi/pseudonymise", false).toBool();
    return a;
}

void AppSettings::save() const {
    QSettings s;
    s.setValue("geometry", geometry);
    s.setValue("windowState", windowState);
    s.setValue("scene", scene);
    s.setValue("task", task);
    s.setValue("method", method);
    s.setValue("speed", speed);
    s.setValue("trainee", trainee);
    s.setValue("overlays", overlays);
    s.setValue("camera", camera);
    s.setValue("language", language);
    if (!database.isEmpty()) storeDatabase(s, database);
}

void AppSettings::saveLanguage(const QString& code) {
    QSettings().setValue("language", code);
}

QString AppSettings::saveDatabase(const QString& url) {
    QSettings s;
    if (url.isEmpty()) {
        s.remove("database");
        return {};
    }
    return storeDatabase(s, url);
}

QString AppSettings::saveLrs() const {
    QSettings s;
    s.setValue("xapi/url", lrsUrl);
    s.setValue("xapi/key", lrsKey);
    s.setValue("xapi/ca-file", lrsCaFile);
    s.setValue("xapi/actor", lrsActor);
    s.setValue("xapi/pseudonymise", lrsPseudonymise);
    s.remove(kLrsSecret);  // never in the file
    const secrets::Outcome w = secrets::write(kLrsSecret, lrsSecret);
    return w.ok ? QString()
                : "the LRS secret is kept only until the program closes (set "
                  "HANDSON_XAPI_SECRET to give it at each start): " +
                      w.error;
}

view::Overlays AppSettings::overlaySet() const {
    try {
        return view::Overlays::parse(overlays.toStdString());
    } catch (const std::invalid_argument&) {
        return {};
    }
}

QString AppSettings::sceneKey(const SceneDescription& scene) {
    const std::vector<std::string> builtIn = builtInScenes();
    const bool named = std::find(builtIn.begin(), builtIn.end(), scene.name) != builtIn.end();
    return QString::fromStdString(named || scene.file.empty() ? scene.name : scene.file);
}

QString AppSettings::savedTrainee() {
    return QSettings().value("trainee").toString();
}

}  // namespace handson::gui
