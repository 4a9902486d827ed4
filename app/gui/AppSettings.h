#pragma once
// The workstation's settings, kept between sessions (QSettings: the window's layout, the last
// scene, task, method, speed, trainee, overlays, camera, language and records database). Read
// once at start, written when the window closes; the language and the database as they change.
// Secrets (the LRS's secret, the records server's password) go to the system keyring
// (SecretStore.h), never to the settings file; one an older version left there in plain text is
// moved to the keyring when read, and removed from the file.

#include <handson/scenes/Scene.h>
#include <handson/view/SceneView.h>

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
    QString database;  ///< empty: the workstation's own file; with its password (keyring)
    /// learning records (xAPI): the LRS's endpoint (empty: none), its key and secret (the
    /// secret from the keyring; the environment's HANDSON_XAPI_* win), the certificate
    /// authority file for HTTPS (empty: the system's), the actor ("account" or "mbox"),
    /// pseudonyms
    QString lrsUrl, lrsKey, lrsSecret, lrsCaFile, lrsActor = "account";
    bool lrsPseudonymise = false;
    /// What the keyring could not do as these settings were read or written ("" when all is
    /// well): a secret kept for this run only, or one left in the settings file.
    QString secretsNote;

    static AppSettings load();
    /// The overlays named (none where the names are not known).
    view::Overlays overlaySet() const;
    /// How a scene is found again: a built-in one by its name, a scene file or a recorded grasp
    /// by its file.
    static QString sceneKey(const SceneDescription& scene);
    void save() const;
    static void saveLanguage(const QString& code);
    /// Empty removes it (the workstation's own file again).
    /// Returns what the keyring could not do ("" when all is well).
    static QString saveDatabase(const QString& url);
    /// The trainee last typed (kept when the records are opened anew).
    static QString savedTrainee();
    /// The LRS settings alone, as the dialog changes them. Returns what the keyring could not
    /// do ("" when all is well).
    QString saveLrs() const;
};

}  // namespace handson::gui
