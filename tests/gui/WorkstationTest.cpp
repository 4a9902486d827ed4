// The workstation a trainer keeps open all day (issue 37): nothing slow on the GUI thread (an
// LRS that accepts and never answers; an export), and secrets in the system keyring, never in
// the settings file. A real window under Xvfb. Run twice by ctest: in a D-Bus session with
// GNOME Keyring's Secret Service running (HANDSON_TEST_KEYRING=running, tests/gui/
// with-keyring.sh), and with no keyring at all (HANDSON_TEST_KEYRING=none).

#include <handson/xapi/Lrs.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QSettings>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest/QtTest>

#include <memory>

#include "AppSettings.h"
#include "MainWindow.h"
#include "TestWindow.h"

using handson::gui::AppSettings;
using handson::gui::MainWindow;

namespace {

QByteArray settingsFile() {
    QSettings s;
    s.sync();
    QFile f(s.fileName());
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QString keyringMode() {
    return qEnvironmentVariable("HANDSON_TEST_KEYRING");
}

/// What the Secret Service holds for the workstation under `key` (QtKeychain's libsecret
/// attributes: user = the key, server = the service), read with secret-tool.
QString inKeyring(const QString& key) {
    QProcess p;
    p.start("secret-tool",
            {"lookup", "user", key, "server",
             QApplication::organizationName() + "/" + QApplication::applicationName()});
    if (!p.waitForFinished(10000)) return "(secret-tool did not answer)";
    return QString::fromUtf8(p.readAllStandardOutput()).trimmed();
}

/// The longest the event loop went without running a 20 ms timer while `act` ran and then
/// until `until` was true (a keyring's answer is awaited in a loop that runs the window's
/// events, so it counts as answering).
qint64 longestStall(const std::function<void()>& act, const std::function<bool()>& until,
                    int timeoutMs, qint64* waitedMs) {
    QElapsedTimer clock, since;
    since.start();
    qint64 worst = 0;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] { worst = std::max(worst, since.restart()); });
    tick.start(20);
    act();
    worst = std::max(worst, since.elapsed());
    clock.start();
    while (!until() && clock.elapsed() < timeoutMs)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    *waitedMs = clock.elapsed();
    return worst;
}

/// Where the window's learning records queue lives for the test's records.
std::string queuePath(const QTemporaryDir& dir) {
    return handson::xapi::defaultQueuePath(
        ("sqlite:" + dir.filePath("records.sqlite")).toStdString());
}

/// A statement waiting for `lrs` since a last session, as the queue keeps one.
bool queueOne(const std::string& path, const QString& lrs, const std::string& trial,
              const std::string& id) {
    handson::xapi::StatementQueue queue(path);
    const nlohmann::json s = {{"id", id},
                              {"actor", {{"mbox", "mailto:a@example.com"}}},
                              {"verb", {{"id", "http://adlnet.gov/expapi/verbs/attempted"}}},
                              {"object", {{"id", "https://example.com/activity"}}}};
    return queue.enqueue(lrs.toStdString(), trial, {s});
}

}  // namespace

class WorkstationTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void aHangingLrsLeavesTheWindowAnswering();
    void secretsGoToTheKeyringNeverToTheSettingsFile();
    void closingWhileTheLrsHangsTakesNoTime();

  private:
    QTemporaryDir dir_;
    std::unique_ptr<MainWindow> window_;
};

void WorkstationTest::initTestCase() {
    QVERIFY2(keyringMode() == "running" || keyringMode() == "none",
             "run through ctest: HANDSON_TEST_KEYRING must say whether a keyring runs");
    QVERIFY(dir_.isValid());
    window_ = handson::test::openTestWindow(dir_);
    QVERIFY(window_);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->sceneLoading(), 120000);
}

void WorkstationTest::cleanupTestCase() {
    window_.reset();
}

// An LRS that takes the connection and never answers: statements that waited since the last
// session are sent on the learning records' own thread; the window goes on answering (its
// timers never stall), the live panel says it is sending, then that the LRS did not answer
// and what still waits.
void WorkstationTest::aHangingLrsLeavesTheWindowAnswering() {
    QTcpServer hanging;  // listens, never accepts: the kernel completes the handshake
    QVERIFY(hanging.listen(QHostAddress::LocalHost));
    const QString lrs = QString("http://127.0.0.1:%1/xAPI/").arg(hanging.serverPort());
    QVERIFY(
        queueOne(queuePath(dir_), lrs, "waiting-trial", "6a1f7c1e-2b1d-4e53-9c1b-0d3e5f7a9b11"));
    bool busy = false;
    QString sending;
    qint64 waited = 0;
    const qint64 stall = longestStall(
        [&] {
            window_->setLrs(lrs, "key", "hanging-secret");
            busy = window_->xapiBusy();
            sending = window_->xapiStatusText();
        },
        [&] { return !window_->xapiBusy(); }, 20000, &waited);
    QVERIFY(busy);
    QVERIFY2(sending.contains("sending"), qPrintable(sending));
    QVERIFY2(!window_->xapiBusy(), "the LRS request never ended");
    QVERIFY2(waited >= 4000, qPrintable(QString("the LRS was given up after %1 ms, not its 5 s "
                                                "timeout")
                                            .arg(waited)));
    qInfo("longest stall of the window while the LRS hung: %lld ms (of %lld ms)", stall, waited);
    // a second at most on a loaded machine; the window that sent on its own thread blocked 5 s
    QVERIFY2(stall < 1000, qPrintable(QString("the window stalled %1 ms").arg(stall)));
    const QString status = window_->xapiStatusText();
    QVERIFY2(status.contains("1 statements waiting for " + lrs), qPrintable(status));
    QVERIFY2(status.contains("did not answer"), qPrintable(status));
    QVERIFY(!status.contains("hanging-secret"));
}

// The LRS's secret and the records server's password: in the keyring when one runs (moved
// there from a settings file an older version wrote), never in the settings file; without a
// keyring, kept for this run only, and the window says so.
void WorkstationTest::secretsGoToTheKeyringNeverToTheSettingsFile() {
    const QString lrs = "http://127.0.0.1:9/xAPI/";  // nothing listens: refused at once
    window_->setLrs(lrs, "key", "keyring-secret-1");
    QTRY_VERIFY_WITH_TIMEOUT(!window_->xapiBusy(), 15000);
    QVERIFY(!settingsFile().isEmpty());
    QVERIFY(!settingsFile().contains("keyring-secret-1"));
    QCOMPARE(AppSettings::load().lrsSecret, QString("keyring-secret-1"));

    // a plain-text secret in the file, as the last version left it
    QSettings().setValue("xapi/secret", "plain-old-secret");
    QVERIFY(settingsFile().contains("plain-old-secret"));
    const AppSettings migrated = AppSettings::load();
    QCOMPARE(migrated.lrsSecret, QString("plain-old-secret"));

    // the records server's password
    const QString db = "postgresql://ann:pg-pass-9@127.0.0.1:5999/records";
    const QString note = AppSettings::saveDatabase(db);
    QVERIFY(!settingsFile().contains("pg-pass-9"));
    QVERIFY2(settingsFile().contains("ann@127.0.0.1:5999/records"), settingsFile().constData());
    QCOMPARE(AppSettings::load().database, db);

    if (keyringMode() == "running") {
        QVERIFY2(migrated.secretsNote.isEmpty(), qPrintable(migrated.secretsNote));
        QVERIFY(!settingsFile().contains("plain-old-secret"));  // moved, and gone from the file
        QCOMPARE(inKeyring("xapi/secret"), QString("plain-old-secret"));
        QVERIFY2(note.isEmpty(), qPrintable(note));
        QCOMPARE(inKeyring("database/postgresql://ann@127.0.0.1:5999/records"),
                 QString("pg-pass-9"));
        QVERIFY2(window_->messageText().isEmpty() || !window_->messageText().contains("keyring"),
                 qPrintable(window_->messageText()));
    } else {
        // no keyring: nothing is lost and nothing new is written in plain text; it is said
        QVERIFY2(window_->messageText().contains("kept only until the program closes"),
                 qPrintable(window_->messageText()));
        QVERIFY2(migrated.secretsNote.contains("stays in the settings file in plain text"),
                 qPrintable(migrated.secretsNote));
        QVERIFY(settingsFile().contains("plain-old-secret"));  // left where it was, not lost
        QVERIFY2(note.contains("kept only until the program closes"), qPrintable(note));
    }
    QSettings().remove("xapi/secret");
    AppSettings::saveDatabase({});
}

// Closing the window while the LRS hangs: the request in flight is cancelled, the window goes
// at once, and the statements stay queued for the next start.
void WorkstationTest::closingWhileTheLrsHangsTakesNoTime() {
    QTcpServer hanging;
    QVERIFY(hanging.listen(QHostAddress::LocalHost));
    const QString lrs = QString("http://127.0.0.1:%1/xAPI/").arg(hanging.serverPort());
    QVERIFY(
        queueOne(queuePath(dir_), lrs, "waiting-trial-2", "6a1f7c1e-2b1d-4e53-9c1b-0d3e5f7a9b12"));
    window_->setLrs(lrs, "key", "s");
    QVERIFY(window_->xapiBusy());
    QTest::qWait(300);  // the request is on its way
    QElapsedTimer clock;
    clock.start();
    window_.reset();
    QVERIFY2(clock.elapsed() < 2500,  // libcurl looks at the flag once a second
             qPrintable(QString("closing took %1 ms").arg(clock.elapsed())));
    handson::xapi::StatementQueue queue(queuePath(dir_));
    QCOMPARE(queue.status(lrs.toStdString()).waiting, 1);
}

int main(int argc, char** argv) {
    return handson::test::runGuiSuite<WorkstationTest>("workstation_tests", argc, argv);
}

#include "WorkstationTest.moc"
