#include "AppSettings.h"

#include <QSettings>

#include <algorithm>

namespace handson::gui {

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
    a.lrsUrl = s.value("xapi/url").toString();
    a.lrsKey = s.value("xapi/key").toString();
    a.lrsSecret = s.value("xapi/secret").toString();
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
    if (!database.isEmpty()) s.setValue("database", database);
}

void AppSettings::saveLanguage(const QString& code) {
    QSettings().setValue("language", code);
}

void AppSettings::saveDatabase(const QString& url) {
    QSettings s;
    if (url.isEmpty())
        s.remove("database");
    else
        s.setValue("database", url);
}

void AppSettings::saveLrs() const {
    QSettings s;
    s.setValue("xapi/url", lrsUrl);
    s.setValue("xapi/key", lrsKey);
    s.setValue("xapi/secret", lrsSecret);
    s.setValue("xapi/actor", lrsActor);
    s.setValue("xapi/pseudonymise", lrsPseudonymise);
}

QString AppSettings::savedTrainee() {
    return QSettings().value("trainee").toString();
}

}  // namespace handson::gui
