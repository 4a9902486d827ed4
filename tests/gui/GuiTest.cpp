// The workstation as a trainee and a trainer use it: a real window (under Xvfb when there is no
// display), driven through its own controls.

#include <handson/core/PartState.h>
#include <handson/core/Skeleton.h>
#include <handson/core/TaskRunner.h>
#include <handson/display/Display.h>
#include <handson/records/Records.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>
#include <handson/view/SceneView.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSurfaceFormat>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest/QtTest>

#include <cmath>
#include <fstream>
#include <functional>

#include "../support/MonadoRuntime.h"
#include "../support/Ports.h"
#include "Dialogs.h"
#include "MainWindow.h"
#include "TestWindow.h"
#include "TrialController.h"

using handson::gui::MainWindow;

namespace {

template <class T>
T* child(QObject* parent, const char* name) {
    T* w = parent->findChild<T*>(name);
    if (!w) qFatal("no widget %s", name);
    return w;
}

/// Picks the item with `data` in a combo box, as a user's click does (the activated signal).
void choose(QComboBox* box, const QString& data) {
    int i = -1;
    for (int k = 0; k < box->count() && i < 0; ++k) {
        if (box->itemData(k).toString() == data) i = k;
    }
    QVERIFY2(i >= 0, qPrintable("no item " + data + " in " + box->objectName()));
    box->setCurrentIndex(i);
    emit box->activated(i);
}

}  // namespace

class GuiTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void cleanupTestCase();
    void loadsEveryBuiltInScene();
    void aScriptedTrialSucceedsIsRatedAndListed();
    void aTrainerSignsInSeesEveryonesSummaryAndExports();
    void switchingMethodInputAndSceneManyTimesKeepsItWorking();
    void aMalformedSceneIsAMessageAndTheWindowGoesOn();
    void aUsersOwnPartIsImportedIntoTheScene();
    void theLanguageSwitchesToChineseAndBack();
    void overlaysAndCamerasFollowTheMenu();
    void theProgramStartsShowsItsWindowAndFallsBackWithoutADisplay();
    void theOpenXrInputShowsARealRuntimesHandsRateAndConfidence();
    void theDesktopHandPicksAndPlacesTheFirstPartThroughTheWindow();
    void aRecordedGraspOpensWithItsObjectAndPlaysThroughTheHand();
    void aPartKnockedOffTheBenchLiesOnTheFloorAndIsPutBack();
    void aHandScriptOfTheUsersOwnIsTheInputLikeTheReference();
    void theTorqueWrenchsClickShowsInTheTaskPanel();

  private:
    void waitLoaded();
    QTemporaryDir dir_;
    std::unique_ptr<MainWindow> window_;
};

void GuiTest::initTestCase() {
    QVERIFY(dir_.isValid());
    window_ = handson::test::openTestWindow(dir_);
    QVERIFY(window_);
    waitLoaded();
    QCOMPARE(window_->sceneName(), QString("workbench"));
}

void GuiTest::cleanupTestCase() {
    window_.reset();
}

void GuiTest::waitLoaded() {
    QTRY_VERIFY_WITH_TIMEOUT(!window_->sceneLoading(), 60000);
    QTest::qWait(100);
}

void GuiTest::loadsEveryBuiltInScene() {
    auto* scenes = child<QComboBox>(window_.get(), "sceneBox");
    for (const std::string& name : handson::builtInScenes()) {
        choose(scenes, QString::fromStdString(name));
        waitLoaded();
        QCOMPARE(window_->sceneName(), QString::fromStdString(name));
        QVERIFY2(window_->messageKind() != "error", qPrintable(window_->messageText()));
        // parts, bench and ghosts are in the view, and it draws
        QVERIFY(window_->sceneView().visibleActors() > 5);
        QTRY_VERIFY_WITH_TIMEOUT(window_->renderRate() > 0.0, 5000);
        auto* tasks = child<QComboBox>(window_.get(), "taskBox");
        QVERIFY(tasks->count() >= 1);
        QVERIFY(!child<QLabel>(window_.get(), "instruction")->text().isEmpty());
    }
}

void GuiTest::aScriptedTrialSucceedsIsRatedAndListed() {
    choose(child<QComboBox>(window_.get(), "sceneBox"), "workbench");
    waitLoaded();
    choose(child<QComboBox>(window_.get(), "methodBox"), "ours");
    choose(child<QComboBox>(window_.get(), "inputBox"), "script");
    choose(child<QComboBox>(window_.get(), "speedBox"), "0");
    auto* trainee = child<QComboBox>(window_.get(), "traineeBox");
    trainee->setEditText("Gui Tester, \"B\"");
    const int rowsBefore = window_->resultRows();
    // learning records to an LRS that is away: the trial's statements wait in the queue
    const QString lrs = QString("http://127.0.0.1:%1/xAPI/").arg(handson::test::freeLoopbackPort());
    window_->setLrs(lrs, "key", "hidden-secret");
    QTRY_VERIFY2(window_->xapiStatusText().contains("all sent to " + lrs),
                 qPrintable(window_->xapiStatusText()));
    QTest::mouseClick(child<QPushButton>(window_.get(), "startButton"), Qt::LeftButton);
    QVERIFY(window_->controller().trialRunning());
    QVERIFY(!child<QPushButton>(window_.get(), "startButton")->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().trialRunning(), 240000);
    QCOMPARE(window_->messageKind(), QString("success"));
    QVERIFY2(window_->messageText().startsWith("Success"), qPrintable(window_->messageText()));
    // sent on the learning records' own thread: the status follows
    QTRY_VERIFY2_WITH_TIMEOUT(window_->xapiStatusText().contains("9 statements waiting for " + lrs),
                              qPrintable(window_->xapiStatusText()), 15000);
    QVERIFY2(window_->xapiStatusText().contains("did not answer"),
             qPrintable(window_->xapiStatusText()));
    QVERIFY(!window_->xapiStatusText().contains("hidden-secret"));
    window_->setLrs("", "", "");
    QTRY_VERIFY2(window_->xapiStatusText().contains("no LRS"),
                 qPrintable(window_->xapiStatusText()));

    // the questionnaire opens after the trial; answer it with its own controls
    QTRY_VERIFY_WITH_TIMEOUT(window_->questionnaire() != nullptr, 5000);
    handson::gui::QuestionnaireDialog* q = window_->questionnaire();
    QTRY_VERIFY(q->isVisible());
    q->setAnswer(0, 9);
    q->setAnswer(1, 7);
    q->setAnswer(2, 10);
    q->setAnswer(3, 6);
    q->setComment("felt solid, 稳定");
    QPushButton* submit = q->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
    QTest::mouseClick(submit, Qt::LeftButton);
    QTRY_VERIFY(window_->questionnaire() == nullptr || !window_->questionnaire()->isVisible());

    // the trial is in the results view, and in the records with its answers
    QTRY_COMPARE(window_->resultRows(), rowsBefore + 1);
    auto* table = child<QTableWidget>(window_.get(), "trialsTable");
    QCOMPARE(table->item(0, 4)->text(), QString("success"));
    QCOMPARE(table->item(0, 2)->text(), QString("ours"));
    auto trainees = window_->records()->trainees();
    const auto who = window_->records()->traineeByName("Gui Tester, \"B\"");
    QVERIFY(who.has_value());
    // the answers are saved on the records' saving thread
    QTRY_VERIFY(window_->records()
                    ->trials(window_->records()->asTrainee(who->id))
                    .at(0)
                    .questionnaire.has_value());
    const auto trials = window_->records()->trials(window_->records()->asTrainee(who->id));
    QCOMPARE(trials.size(), std::size_t(1));
    QVERIFY(trials[0].success);
    QVERIFY(trials[0].questionnaire.has_value());
    QCOMPARE(trials[0].questionnaire->stability, 10);
    QCOMPARE(QString::fromStdString(trials[0].questionnaire->comment), QString("felt solid, 稳定"));
    QCOMPARE(QString::fromStdString(trials[0].input.format), QString("hand-script"));

    // and it replays from the results view
    table->selectRow(0);
    QTest::mouseClick(child<QPushButton>(window_.get(), "replayButton"), Qt::LeftButton);
    QVERIFY2(window_->messageText().startsWith("Replaying"), qPrintable(window_->messageText()));
    QCOMPARE(window_->controller().input(), handson::gui::InputKind::Replay);
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().playhead() > 0.5, 10000);
    child<QPushButton>(window_.get(), "pauseButton")->setChecked(true);
    const double at = window_->controller().playhead();
    QTest::qWait(300);
    QCOMPARE(window_->controller().playhead(), at);
    // a seek works in the background: the window keeps answering (a timer fires meanwhile)
    bool answered = false;
    QTimer::singleShot(0, [&] { answered = true; });
    window_->controller().seek(2.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().seeking(), 10000);
    QVERIFY(answered);
    QCOMPARE(window_->controller().playhead(), 2.0);
    QVERIFY(window_->controller().run() != nullptr);
    // back, then forward past where it was: the state is the one playing reaches
    window_->controller().seek(0.5);
    window_->controller().seek(3.0);  // replaces the seek still working
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().seeking(), 10000);
    QCOMPARE(window_->controller().playhead(), 3.0);
    QVERIFY(window_->controller().run()->time() <= 3.0 + 1e-9);
    QVERIFY(window_->controller().run()->time() > 2.9);
    const auto poses = [&] {
        std::vector<double> out;
        const handson::SceneInstance& instance = window_->controller().run()->instance();
        for (const auto& [id, part] : instance.movableParts()) {
            const handson::Pose p = instance.simulation().physics().pose(part);
            out.insert(out.end(), {p.position.x(), p.position.y(), p.position.z(), p.rotation.w(),
                                   p.rotation.x(), p.rotation.y(), p.rotation.z()});
        }
        return out;
    };
    const std::vector<double> reached = poses();
    window_->controller().seek(0.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().seeking(), 10000);
    window_->controller().seek(3.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().seeking(), 10000);
    QVERIFY(poses() == reached);  // bit for bit, however the seeks went
    // once the keyframes are built, a seek starts from the one before it: the same state
    QVERIFY(window_->controller().keyframes() != nullptr);
    QTRY_VERIFY_WITH_TIMEOUT(window_->controller().keyframes()->complete(), 60000);
    QVERIFY(window_->controller().keyframes()->size() >= 2);
    window_->controller().seek(0.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().seeking(), 10000);
    window_->controller().seek(3.0);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().seeking(), 10000);
    QVERIFY(poses() == reached);
    child<QPushButton>(window_.get(), "pauseButton")->setChecked(false);
    window_->controller().abortTrial();
    // an ablation's trial replays with its settings ("ours+no-bind": no hard bind), and the
    // next trial is the panel's method alone again
    window_->controller().setVariant(handson::methodVariantFromName("ours+no-bind"));
    QCOMPARE(window_->controller().method(), handson::InteractionMethod::Ours);
    QVERIFY(std::isinf(window_->controller().handSettings().bindSpeed));
    QVERIFY(window_->controller().run() != nullptr);
    QVERIFY(std::isinf(window_->controller().run()->instance().simulation().settings().bindSpeed));
    choose(child<QComboBox>(window_.get(), "methodBox"), "gesture");
    choose(child<QComboBox>(window_.get(), "methodBox"), "ours");
    QVERIFY(!std::isinf(window_->controller().handSettings().bindSpeed));
    choose(child<QComboBox>(window_.get(), "inputBox"), "desktop");
    choose(child<QComboBox>(window_.get(), "speedBox"), "1");
}

namespace {

/// Fills the trainer sign-in dialog once it is up, and accepts it.
void answerSignIn(const QString& name, const QString& password) {
    QTimer::singleShot(200, [name, password] {
        auto* dialog =
            qobject_cast<handson::gui::TrainerDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        dialog->setName(name);
        dialog->setPassword(password);
        dialog->accept();
    });
}

}  // namespace

void GuiTest::aTrainerSignsInSeesEveryonesSummaryAndExports() {
    const QString out = dir_.filePath("export");
    QVERIFY(!window_->exportTo(out, false));  // nobody signed in
    QCOMPARE(window_->messageKind(), QString("error"));
    // the first sign-in of an empty database makes the account
    answerSignIn("Ms Li", "a long trainer password");
    QTest::mouseClick(child<QPushButton>(window_.get(), "signInButton"), Qt::LeftButton);
    QTRY_VERIFY(child<QPushButton>(window_.get(), "signInButton")->text().contains("Ms Li"));
    auto* summary = child<QTableWidget>(window_.get(), "summaryTable");
    QTRY_VERIFY(summary->rowCount() >= 1);
    QCOMPARE(summary->item(0, 1)->text(), QString("ours"));
    QVERIFY(!child<QLabel>(window_.get(), "chart")->pixmap(Qt::ReturnByValue).isNull());
    QVERIFY(window_->exportTo(out, true));  // written in the background
    QTRY_VERIFY_WITH_TIMEOUT(!window_->exporting(), 30000);
    QCOMPARE(window_->messageKind(), QString("success"));
    QVERIFY(QFile::exists(out + "/trials.csv"));
    QVERIFY(QFile::exists(out + "/summary.csv"));
    QFile csv(out + "/trials.csv");
    QVERIFY(csv.open(QIODevice::ReadOnly));
    QVERIFY(!csv.readAll().contains("Gui Tester"));  // pseudonymised
    // a wrong password is refused, with a message
    answerSignIn("Ms Li", "not the password");
    QTest::mouseClick(child<QPushButton>(window_.get(), "signInButton"), Qt::LeftButton);
    QTRY_COMPARE(window_->messageKind(), QString("error"));
    QVERIFY2(window_->messageText().contains("wrong password"), qPrintable(window_->messageText()));
}

void GuiTest::switchingMethodInputAndSceneManyTimesKeepsItWorking() {
    auto* methods = child<QComboBox>(window_.get(), "methodBox");
    auto* inputs = child<QComboBox>(window_.get(), "inputBox");
    auto* scenes = child<QComboBox>(window_.get(), "sceneBox");
    const QStringList methodNames = {"ours", "physics", "gesture", "controller"};
    const QStringList inputNames = {"desktop", "script", "leap", "openxr"};
    const auto sceneNames = handson::builtInScenes();
    for (int i = 0; i < 24; ++i) {
        choose(methods, methodNames[i % methodNames.size()]);
        choose(inputs, inputNames[(i / 2) % inputNames.size()]);
        if (i % 4 == 3) {
            choose(scenes, QString::fromStdString(
                               sceneNames[static_cast<std::size_t>(i / 4) % sceneNames.size()]));
            waitLoaded();
        }
        QTest::qWait(30);
        QVERIFY(window_->controller().run() != nullptr);
    }
    // still a working window: a trial starts and stops, the view draws
    choose(inputs, "desktop");
    child<QComboBox>(window_.get(), "traineeBox")->setEditText("Switcher");
    QTest::mouseClick(child<QPushButton>(window_.get(), "startButton"), Qt::LeftButton);
    QVERIFY(window_->controller().trialRunning());
    QTest::mouseClick(child<QPushButton>(window_.get(), "stopButton"), Qt::LeftButton);
    QVERIFY(!window_->controller().trialRunning());
    QVERIFY(child<QPushButton>(window_.get(), "startButton")->isEnabled());
    QTRY_VERIFY_WITH_TIMEOUT(window_->renderRate() > 0.0, 5000);
}

void GuiTest::aMalformedSceneIsAMessageAndTheWindowGoesOn() {
    choose(child<QComboBox>(window_.get(), "sceneBox"), "workbench");
    waitLoaded();
    const QString bad = dir_.filePath("broken-scene.json");
    {
        std::ofstream out(bad.toStdString());
        out << "{\n  \"format\": \"handson-scene\",\n  \"version\": 1,\n  \"name\": 42\n}\n";
    }
    QVERIFY(window_->loadScene(bad));
    waitLoaded();
    QCOMPARE(window_->messageKind(), QString("error"));
    QVERIFY2(window_->messageText().contains("broken-scene.json"),
             qPrintable(window_->messageText()));
    QVERIFY2(window_->messageText().contains(":"), qPrintable(window_->messageText()));
    QCOMPARE(window_->sceneName(), QString("workbench"));  // the scene shown stays
    QVERIFY(window_->loadScene(dir_.filePath("no-such-file.json")));
    waitLoaded();
    QCOMPARE(window_->messageKind(), QString("error"));
    choose(child<QComboBox>(window_.get(), "sceneBox"), "race-car");
    waitLoaded();
    QCOMPARE(window_->sceneName(), QString("race-car"));
}

void GuiTest::aUsersOwnPartIsImportedIntoTheScene() {
    choose(child<QComboBox>(window_.get(), "sceneBox"), "workbench");
    waitLoaded();
    const std::size_t parts = window_->controller().scene().parts.size();
    const int actors = window_->sceneView().visibleActors();
    // a 40 mm cube in millimetres, ASCII STL, as CAD exports it
    const QString stl = dir_.filePath("bracket.stl");
    {
        std::ofstream out(stl.toStdString());
        const double v[8][3] = {{0, 0, 0},  {40, 0, 0},  {40, 40, 0},  {0, 40, 0},
                                {0, 0, 40}, {40, 0, 40}, {40, 40, 40}, {0, 40, 40}};
        const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                              {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
        out << "solid bracket\n";
        for (const auto& tri : f) {
            out << " facet normal 0 0 0\n  outer loop\n";
            for (int k : tri)
                out << "   vertex " << v[k][0] << " " << v[k][1] << " " << v[k][2] << "\n";
            out << "  endloop\n endfacet\n";
        }
        out << "endsolid bracket\n";
    }
    QVERIFY(window_->importPartFile(stl, 0.001));
    waitLoaded();
    QVERIFY2(window_->messageKind() != "error", qPrintable(window_->messageText()));
    QCOMPARE(window_->controller().scene().parts.size(), parts + 1);
    QCOMPARE(QString::fromStdString(window_->controller().scene().parts.back().name),
             QString("bracket"));
    QTRY_VERIFY(window_->sceneView().visibleActors() == actors + 1);
    // a STEP part (../shared/cad): its own unit, no question asked
    const QString step = QString(HANDSON_SHARED_DIR) + "/cad/M6-1x12-countersunk-screw.step";
    QVERIFY2(QFile::exists(step), qPrintable(step + " is missing: the tests need ../shared/cad"));
    QVERIFY(window_->importPartFile(step, 1.0));
    waitLoaded();
    QVERIFY2(window_->messageKind() != "error", qPrintable(window_->messageText()));
    QCOMPARE(window_->controller().scene().parts.size(), parts + 2);
    QCOMPARE(QString::fromStdString(window_->controller().scene().parts.back().name),
             QString("M6-1x12-countersunk-screw"));
    QTRY_VERIFY(window_->sceneView().visibleActors() == actors + 2);
    // a file that is not a mesh: a message naming it, and the scene stays as it was
    const QString junk = dir_.filePath("junk.stl");
    {
        std::ofstream out(junk.toStdString());
        out << "this is not a mesh\n";
    }
    QVERIFY(window_->importPartFile(junk, 0.001));
    waitLoaded();
    QCOMPARE(window_->messageKind(), QString("error"));
    QVERIFY2(window_->messageText().contains("junk.stl"), qPrintable(window_->messageText()));
    QCOMPARE(window_->controller().scene().parts.size(), parts + 2);
}

void GuiTest::theLanguageSwitchesToChineseAndBack() {
    auto* start = child<QPushButton>(window_.get(), "startButton");
    QCOMPARE(start->text(), QString("Start trial"));
    window_->setLanguage("zh_CN");
    QCOMPARE(start->text(), QString::fromUtf8("开始试验"));
    QCOMPARE(window_->windowTitle(), QString::fromUtf8("HandsOn — 装配培训"));
    window_->setLanguage("en");
    QCOMPARE(start->text(), QString("Start trial"));
}

void GuiTest::overlaysAndCamerasFollowTheMenu() {
    const int plain = window_->sceneView().visibleActors();
    for (QAction* a : window_->findChildren<QAction*>()) {
        if (a->isCheckable() && a->shortcut().toString().startsWith("Ctrl+Shift+"))
            a->setChecked(true);
    }
    QVERIFY(window_->sceneView().overlays().particles);
    QVERIFY(window_->sceneView().overlays().graspPair);
    QTRY_VERIFY(window_->sceneView().visibleActors() >= plain);
    for (QAction* a : window_->findChildren<QAction*>()) {
        if (a->isCheckable() && a->shortcut().toString().startsWith("Ctrl+Shift+"))
            a->setChecked(false);
    }
    QVERIFY(!window_->sceneView().overlays().any());
    for (const char* key : {"Ctrl+2", "Ctrl+3", "Ctrl+1"}) {
        for (QAction* a : window_->findChildren<QAction*>()) {
            if (a->shortcut() == QKeySequence(key)) a->trigger();
        }
        QTest::qWait(50);
    }
    QVERIFY(window_->isVisible());
}

void GuiTest::theProgramStartsShowsItsWindowAndFallsBackWithoutADisplay() {
    // the real program, as a user starts it
    QProcess gui;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("XDG_CONFIG_HOME", dir_.filePath("program-config"));
    gui.setProcessEnvironment(env);
    const QString shot = dir_.filePath("window.png");
    gui.start(HANDSON_GUI, {"--scene", "race-car", "--db", "sqlite:" + dir_.filePath("p.sqlite"),
                            "--screenshot", shot});
    QVERIFY(gui.waitForFinished(120000));
    QCOMPARE(gui.exitCode(), 0);
    const QImage image(shot);
    QVERIFY2(!image.isNull(), qPrintable(gui.readAllStandardError()));
    QVERIFY(image.width() >= 800 && image.height() >= 500);

    // no display: it says so and runs the headless demo
    QProcess headless;
    env.remove("DISPLAY");
    env.remove("WAYLAND_DISPLAY");
    env.remove("QT_QPA_PLATFORM");
    headless.setProcessEnvironment(env);
    headless.start(HANDSON_GUI, QStringList{});
    QVERIFY(headless.waitForFinished(120000));
    QCOMPARE(headless.exitCode(), 0);
    QVERIFY(QString(headless.readAllStandardError()).contains("no display"));
    QVERIFY(QString(headless.readAllStandardOutput()).contains("frames read"));
}

void GuiTest::theOpenXrInputShowsARealRuntimesHandsRateAndConfidence() {
    // Monado (in-process, headless), the test's hands arriving over its remote driver
    handson::test::MonadoRuntime runtime;
    QVERIFY2(runtime.available(), "Monado is not built (target monado_runtime)");
    choose(child<QComboBox>(window_.get(), "methodBox"), "ours");  // hands, not wands
    auto* inputs = child<QComboBox>(window_.get(), "inputBox");
    choose(inputs, "openxr");
    handson::test::MonadoRemote remote;
    QVERIFY2(remote.connect(runtime.port()), "no remote driver listening");
    auto* device = child<QLabel>(window_.get(), "device");
    int i = 0;
    auto sway = [&] {  // tracked hands never stand still
        const float x = 0.02f * std::sin(0.2f * static_cast<float>(++i));
        remote.set(true, {-0.2f + x, 1.3f, -0.5f}, 0.2f);
        remote.set(false, {0.2f + x, 1.3f, -0.5f}, 0.2f);
        remote.send();
    };
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 3000) {
        sway();
        QTest::qWait(16);
    }
    const auto status = window_->controller().trackerStatus();
    QVERIFY(status.has_value());
    QCOMPARE(status->state, handson::TrackerState::Streaming);
    QVERIFY2(status->frameRate > 60.0 && status->frameRate < 100.0,
             qPrintable(QString::number(status->frameRate)));
    QVERIFY(status->confidence > 0.5);
    const QString text = device->text();
    QVERIFY2(text.contains("streaming") && text.contains("Hz") && text.contains("confidence"),
             qPrintable(text));
    // both hands are in the simulation
    const handson::TrialRun* run = window_->controller().run();
    QVERIFY(run != nullptr);
    const handson::Simulation& sim = run->instance().simulation();
    QVERIFY(sim.hands().hand(handson::Side::Left).active);
    QVERIFY(sim.hands().hand(handson::Side::Right).active);
    window_->grab().save(dir_.filePath("openxr.png"));
    remote.close();
    choose(inputs, "desktop");
}

// A user at the desktop: the workbench's first part (the wooden ball) taken and put on its
// place with the desktop hand, driven only through the window's events (mouse moves for the
// screen plane, wheel notches for depth, the right button to pinch), as a person steers it by
// watching: each tick's events follow from where the hand and the ball are now.
void GuiTest::theDesktopHandPicksAndPlacesTheFirstPartThroughTheWindow() {
    using handson::Vec3;
    choose(child<QComboBox>(window_.get(), "sceneBox"), "workbench");
    waitLoaded();
    choose(child<QComboBox>(window_.get(), "methodBox"), "ours");
    choose(child<QComboBox>(window_.get(), "inputBox"), "desktop");
    child<QComboBox>(window_.get(), "traineeBox")->setEditText("Desktop User");
    QTest::mouseClick(child<QPushButton>(window_.get(), "startButton"), Qt::LeftButton);
    QVERIFY(window_->controller().trialRunning());
    QWidget* view = child<QWidget>(window_.get(), "sceneView");
    view->setFocus();
    const auto sim = [&]() -> const handson::Simulation& {
        return window_->controller().run()->instance().simulation();
    };
    const handson::ScenePart& ball = window_->controller().run()->instance().part("sphere");
    const Vec3 place(-0.4, 0.023, -0.16);  // the ball's target (workbench.json)
    const auto hand = [&]() -> const handson::HandState& {
        return sim().hands().hand(handson::Side::Right);
    };
    const auto palm = [&] { return hand().pose.bones[handson::kPalmBone].position; };
    const auto tip = [&](int finger) {
        const int b = handson::boneIndex(finger, 2);
        const handson::Pose& pose = hand().pose.bones[static_cast<std::size_t>(b)];
        const double len = hand().model->boneShapes[static_cast<std::size_t>(b)].length;
        return Vec3(pose.position + pose.rotation * Vec3(0.0, 0.0, len));
    };
    const auto ballAt = [&] { return sim().physics().pose(ball.simId).position; };

    // the events: a mouse move of (dx, dy) pixels (up positive), `notches` of the wheel
    QPoint cursor(0, 0);  // where the view last saw the mouse
    const auto steer = [&](const Vec3& move) {
        constexpr double kMetresPerPixel = 0.0006, kMetresPerNotch = 0.01, kStep = 0.004;
        const Vec3 m = move.cwiseMax(Vec3::Constant(-kStep)).cwiseMin(Vec3::Constant(kStep));
        const QPoint d(static_cast<int>(std::lround(m.x() / kMetresPerPixel)),
                       -static_cast<int>(std::lround(m.y() / kMetresPerPixel)));
        if (!d.isNull()) {
            cursor += d;
            QMouseEvent e(QEvent::MouseMove, QPointF{cursor}, Qt::NoButton, Qt::NoButton,
                          Qt::NoModifier);
            QApplication::sendEvent(view, &e);
        }
        const int angle = static_cast<int>(std::lround(-m.z() / kMetresPerNotch * 120.0));
        if (angle != 0) {
            QWheelEvent e(QPointF{cursor}, QPointF{cursor}, QPoint(), QPoint(0, angle),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(view, &e);
        }
        QTest::qWait(16);
    };
    // steers until `where()` is within 3 mm of `to`, at most `ms`
    const auto bring = [&](const std::function<Vec3()>& where, const Vec3& to, int ms) {
        QElapsedTimer t;
        t.start();
        while ((to - where()).norm() > 0.003) {
            if (t.elapsed() > ms) return false;
            steer(to - where());
        }
        return true;
    };
    const auto pinch = [&](bool down) {
        QMouseEvent e(down ? QEvent::MouseButtonPress : QEvent::MouseButtonRelease, QPointF{cursor},
                      Qt::RightButton, down ? Qt::RightButton : Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view, &e);
    };
    QTRY_VERIFY_WITH_TIMEOUT(hand().active, 5000);

    // where a full pinch closes, seen from the palm: tried in the air first
    QVERIFY(bring(palm, Vec3(-0.2, 0.15, 0.1), 8000));
    pinch(true);
    QTest::qWait(700);
    const Vec3 closes = tip(0) - palm();  // the thumb barely moves: the index closes onto it
    pinch(false);
    QTest::qWait(700);

    // over the ball, down beside it with the thumb against its near side (the ball's radius is
    // 2 cm), pinch until it is held: the index sweeps in and presses it onto the thumb
    const Vec3 ball0 = ballAt();
    const Vec3 grip = ball0 + Vec3(0.0, 0.008, 0.024) - closes;
    QVERIFY(bring(palm, Vec3(grip + Vec3(0.0, 0.06, 0.0)), 8000));
    QVERIFY(bring(palm, grip, 4000));
    pinch(true);
    bool held = false;
    QElapsedTimer closing;
    closing.start();
    while (closing.elapsed() < 1000) {  // the pinch closes fully in 0.4 s
        QTest::qWait(16);
        held = held || handson::isHeld(sim().status(ball.simId).state);
    }
    QVERIFY2(held, "the pinch never took the ball");
    // the desktop pinch goes on closing while the button is held, to 16 mm between the tips,
    // through the 4 cm ball: it is held all the same
    QVERIFY(handson::isHeld(sim().status(ball.simId).state));
    // lifted, carried over its place, lowered onto it, let go
    QVERIFY2(bring(ballAt, Vec3(ball0 + Vec3(0.0, 0.08, 0.0)), 6000), "the ball was not lifted");
    QVERIFY2(bring(ballAt, Vec3(place + Vec3(0.0, 0.08, 0.0)), 8000), "not carried");
    QVERIFY2(bring(ballAt, Vec3(place + Vec3(0.0, 0.004, 0.0)), 6000), "not lowered");
    pinch(false);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->controller().run()->runner().progress().empty() &&
                                 window_->controller().run()->runner().progress()[0].done,
                             4000);
    QVERIFY((ballAt() - place).norm() < 0.015);
    window_->grab().save(dir_.filePath("desktop-placed.png"));
    QTest::mouseClick(child<QPushButton>(window_.get(), "stopButton"), Qt::LeftButton);
    QVERIFY(!window_->controller().trialRunning());
}

int main(int argc, char** argv) {
    return handson::test::runGuiSuite<GuiTest>("gui_tests", argc, argv);
}

#include "GuiTest.moc"

// A real recorded grasp (../shared/real-grasps, DexYCB) opened as a trainer would: its scene is
// the recording's object on a bench the size of its table, its hand the input; played with ours
// the hand picks the mustard bottle up and the task (lift it) is done, as grasp-replay scores it.
// A broken recording is a message naming the file, and the scene stays.
void GuiTest::aRecordedGraspOpensWithItsObjectAndPlaysThroughTheHand() {
    const QString dir = qEnvironmentVariableIsSet("HANDSON_REAL_GRASPS")
                            ? qEnvironmentVariable("HANDSON_REAL_GRASPS")
                            : QString(HANDSON_REAL_GRASPS_DIR);
    const QString file = dir + "/006_mustard_bottle/left-subject-01-20200709_143340.json";
    QVERIFY2(QFile::exists(file),
             qPrintable(file + " does not exist: the tests need ../shared/real-grasps beside the "
                               "checkout, or HANDSON_REAL_GRASPS pointing at it"));
    choose(child<QComboBox>(window_.get(), "methodBox"), "ours");
    QVERIFY(window_->openRecordedGrasp(file));
    waitLoaded();
    QVERIFY2(window_->messageKind() != "error", qPrintable(window_->messageText()));
    QCOMPARE(window_->sceneName(), QString("recorded-grasp"));
    handson::gui::TrialController& c = window_->controller();
    QCOMPARE(c.scene().parts.size(), std::size_t(1));
    QCOMPARE(QString::fromStdString(c.scene().parts[0].name), QString("006_mustard_bottle"));
    QCOMPARE(c.input(), handson::gui::InputKind::Recording);
    QVERIFY(c.inputDuration() > 2.0);
    QVERIFY(window_->sceneView().visibleActors() >= 3);  // the bench, the bottle, the hand

    const auto bottle = [&] {
        const handson::ScenePart& p = c.run()->instance().part("object");
        return c.run()->instance().simulation().physics().pose(p.simId).position;
    };
    const double startY = bottle().y();
    c.setPaused(true);
    c.seek(c.inputDuration());
    QTRY_VERIFY_WITH_TIMEOUT(!c.seeking(), 60000);
    QVERIFY2(bottle().y() > startY + 0.05,
             qPrintable(QString("the bottle rose %1 m").arg(bottle().y() - startY)));
    const handson::ScenePart& p = c.run()->instance().part("object");
    QVERIFY(handson::isHeld(c.run()->instance().simulation().status(p.simId).state));
    QCOMPARE(c.run()->runner().stepsDone(), 1);
    const QImage shot = window_->grab().toImage();
    QVERIFY(shot.save(dir_.filePath("recorded-grasp.png")));

    // a recording cut short: a message naming it, the scene as it was
    const QString cut = dir_.filePath("cut.json");
    {
        QFile in(file);
        QVERIFY(in.open(QIODevice::ReadOnly));
        const QByteArray all = in.readAll();
        QFile out(cut);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(all.left(all.size() / 2));
    }
    QVERIFY(window_->openRecordedGrasp(cut));
    waitLoaded();
    QCOMPARE(window_->messageKind(), QString("error"));
    QVERIFY2(window_->messageText().contains("cut.json"), qPrintable(window_->messageText()));
    QCOMPARE(window_->sceneName(), QString("recorded-grasp"));
    c.setPaused(false);
}

// A part that falls off the bench comes to rest on the room's floor, which the view then draws,
// the live panel says so, and Trial > Put the parts back puts it where the scene has it
void GuiTest::aPartKnockedOffTheBenchLiesOnTheFloorAndIsPutBack() {
    choose(child<QComboBox>(window_.get(), "sceneBox"), "workbench");
    waitLoaded();
    choose(child<QComboBox>(window_.get(), "inputBox"), "desktop");
    handson::gui::TrialController& c = window_->controller();
    const auto ball = [&]() -> const handson::ScenePart& {
        return c.run()->instance().part("sphere");
    };
    const auto physics = [&]() -> handson::PhysicsWorld& {
        return const_cast<handson::TrialRun*>(c.run())->instance().simulation().physics();
    };
    const handson::Vec3 start = physics().pose(ball().simId).position;
    QVERIFY(!window_->sceneView().floorShown());  // nothing on it: not drawn
    handson::Pose over;
    over.position = handson::Vec3(1.0, 0.1, 0.3);  // beyond the bench's edge
    physics().setPose(ball().simId, over);
    QTRY_VERIFY_WITH_TIMEOUT(physics().onFloor(ball().simId), 10000);
    QVERIFY(physics().pose(ball().simId).position.y() < -0.7);
    QTRY_VERIFY_WITH_TIMEOUT(window_->sceneView().floorShown(), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(
        child<QLabel>(window_.get(), "live")->text().contains("on the floor: Wooden ball"), 5000);
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    const QImage shot = window_->grab().toImage();
    QVERIFY(shot.save(dir_.filePath("floor.png")));
    window_->resetParts();
    QVERIFY(!physics().onFloor(ball().simId));
    QVERIFY((physics().pose(ball().simId).position - start).norm() < 0.01);
    QTRY_VERIFY_WITH_TIMEOUT(!child<QLabel>(window_.get(), "live")->text().contains("on the floor"),
                             5000);
    QTRY_VERIFY_WITH_TIMEOUT(!window_->sceneView().floorShown(), 5000);
}  // `handson --input FILE.json` with a hand script of the user's own (as `handson-cli run --input`
// takes it): it is compiled against the scene and played, not refused as a malformed Leap
// recording. Here three of the fastening task's regrips: the screw turns one turn in.
void GuiTest::aHandScriptOfTheUsersOwnIsTheInputLikeTheReference() {
    std::string actions = R"({"do": "wait", "seconds": 0.3})";
    for (int i = 0; i < 3; ++i) {
        actions += R"(, {"do": "reach", "part": "screw", "depth_mm": 2.6},
            {"do": "grasp", "lift_mm": 0}, {"do": "turn", "degrees": -120}, {"do": "release"})";
    }
    const QString file = dir_.filePath("my-run-in.json");
    {
        QFile out(file);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(QByteArray::fromStdString(
            R"({"format": "handson-script", "version": 1, "scene": "fastening", "task": "run-in",
  "hand": "right", "rate_hz": 90, "start": [0.0, 0.2, 0.15], "actions": [)" +
            actions + "]}"));
    }
    handson::gui::LaunchOptions options;
    options.scene = "fastening";
    options.task = "run-in";
    options.input = file;
    options.database = "sqlite:" + dir_.filePath("own-script.sqlite");
    options.language = "en";
    MainWindow window(options);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(!window.sceneLoading(), 60000);
    QVERIFY2(window.messageKind() != "error", qPrintable(window.messageText()));
    handson::gui::TrialController& c = window.controller();
    QCOMPARE(c.input(), handson::gui::InputKind::Script);
    QVERIFY(c.inputDuration() > 5.0);
    c.setPaused(true);
    c.seek(c.inputDuration());
    QTRY_VERIFY_WITH_TIMEOUT(!c.seeking(), 60000);
    const handson::StepProgress& step = c.run()->runner().progress().at(0);
    QVERIFY2(step.turns > 0.9 && step.turns < 1.1, qPrintable(QString::number(step.turns)));
    QVERIFY(!step.done);  // one turn of four: not seated yet
    // the task panel says how the screw stands: running in, its torque and turns
    QTRY_VERIFY_WITH_TIMEOUT(child<QLabel>(&window, "fastening")->text().contains("running in"),
                             5000);
    QVERIFY(child<QLabel>(&window, "fastening")->isVisible());
    const QString shown = child<QLabel>(&window, "fastening")->text();
    QVERIFY2(shown.contains("Screw M8 hex head") && shown.contains("running in") &&
                 shown.contains(QString::number(step.turns, 'f', 2) + " turns"),
             qPrintable(shown));
    QVERIFY2(!shown.contains("CLICK"), qPrintable(shown));
}

void GuiTest::theTorqueWrenchsClickShowsInTheTaskPanel() {
    handson::gui::LaunchOptions options;
    options.scene = "fastening";
    options.task = "torque";
    options.input = "script";  // the task's reference script
    options.database = "sqlite:" + dir_.filePath("torque-click.sqlite");
    options.language = "en";
    MainWindow window(options);
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY_WITH_TIMEOUT(!window.sceneLoading(), 60000);
    QVERIFY2(window.messageKind() != "error", qPrintable(window.messageText()));
    handson::gui::TrialController& c = window.controller();
    auto* label = child<QLabel>(&window, "fastening");
    QVERIFY(label->text().isEmpty());  // nothing turned yet
    c.setPaused(true);
    // the wrench's swing: the click is in the last seconds of the reference script
    const auto clicked = [&] {
        for (const handson::FasteningEvent& e :
             c.run()->instance().simulation().fastening().events())
            if (e.kind == handson::FasteningEvent::Kind::Click) return e.time;
        return -1.0;
    };
    c.seek(c.inputDuration());
    QTRY_VERIFY_WITH_TIMEOUT(!c.seeking(), 60000);
    const double at = clicked();
    QVERIFY2(at > 0.0, "the reference script's wrench clicks");
    c.seek(at + 0.5);  // just after it: shown, highlighted
    QTRY_VERIFY_WITH_TIMEOUT(!c.seeking(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(label->text().contains("CLICK at 10.0 N·m (1 clicks)"), 5000);
    QVERIFY2(label->text().contains("seated") && label->text().contains("#1d7a33"),
             qPrintable(label->text()));
    c.seek(at - 1.0);  // before it: the wrench on, no click yet
    QTRY_VERIFY_WITH_TIMEOUT(!c.seeking(), 60000);
    QTRY_VERIFY_WITH_TIMEOUT(!label->text().contains("CLICK"), 5000);
    QVERIFY2(label->text().contains("torque-wrench on"), qPrintable(label->text()));
}
