#pragma once
// The workstation's settings, kept between sessions (QSettings: the window's layout, the last
// scene, task, method, speed, trainee, overlays, camera, language and records database). Read
// once at start, written when the window closes; the language and the database as they change.

#include <QByteArray>
#include <QString>

namespace handson::gui {

struct AppSettings {
    QByteArray geometry;
    QByteArray windowState;  ///< empty: the first start (the default layout)
    QString scene = "workbench";
    QString task;
    QString method = "ours";
    double speed = 1.0;
    QString trainee;
    QString overlays;  ///< view::Overlays::names()
    int camera = 0;    ///< 0..2
    QString language = "en";
    QString database;  ///< empty: the workstation's own file
    /// learning records (xAPI): the LRS's endpoint (empty: none), its key and secret (the
    /// environment's HANDSON_XAPI_* win), the actor ("account" or "mbox"), pseudonyms
    QString lrsUrl, lrsKey, lrsSecret, lrsActor = "account";
    bool lrsPseudonymise = false;

    static AppSettings load();
    void save() const;
    static void saveLanguage(const QString& code);
    /// Empty removes it (the workstation's own file again).
    static void saveDatabase(const QString& url);
    /// The trainee last typed (kept when the records are opened anew).
    static QString savedTrainee();
    /// The LRS settings alone, as the dialog changes them.
    void saveLrs() const;
};

}  // namespace handson::gui
