#include "MainWindow.h"

#include <handson/devices/HandObjectRecording.h>
#include <handson/graspreplay/GraspReplay.h>
#include <handson/records/Database.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/view/SceneView.h>

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLibraryInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QStatusBar>
#include <QVBoxLayout>

#include <utility>

#include "AppSettings.h"
#include "Dialogs.h"
#include "LivePanel.h"
#include "MainMenus.h"
#include "MessageBar.h"
#include "RecordsDesk.h"
#include "RecordsSession.h"
#include "ReplayPanel.h"
#include "ResultsPanel.h"
#include "SceneLoader.h"
#include "TaskPanel.h"
#include "TrialController.h"
#include "TrialPanel.h"
#include "Viewport.h"

// the translations are a resource of this static library: registered by hand
static void initTranslationResources() {
    Q_INIT_RESOURCE(handson_i18n);
}

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

MainWindow::MainWindow(const LaunchOptions& options, QWidget* parent)
    : QMainWindow(parent), controller_(std::make_unique<TrialController>()) {
    setObjectName("mainWindow");
    initTranslationResources();
    buildUi();
    connectPanels();
    restoreSettings(options);
    retranslate();
    liveTimer_.start(200);
    livePanel_->startUsbScan();
}

MainWindow::~MainWindow() {
    // the view, the panels and their timers refer to the controller and the records, which go
    // with this class's members: they go first (QWidget's own destructor would still send them
    // events, the view's filter among them, after the controller is gone; found by ASan). The
    // records first of all: an LRS request in flight is cancelled.
    liveTimer_.stop();
    delete desk_;
    desk_ = nullptr;
    delete viewport_;
    viewport_ = nullptr;
    qDeleteAll(findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly));
}

// --- building and wiring -------------------------------------------------------------------

void MainWindow::buildUi() {
    auto* central = new QWidget;
    auto* layout = new QVBoxLayout(central);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(0);
    messageBar_ = new MessageBar;
    layout->addWidget(messageBar_);

    viewport_ = new Viewport(*controller_, this);
    layout->addWidget(viewport_->widget(), 1);
    setCentralWidget(central);
    loader_ = new SceneLoader(this);

    const auto dock = [this](QDockWidget*& d, const char* name, QWidget* panel,
                             Qt::DockWidgetArea area) {
        d = new QDockWidget(this);
        d->setObjectName(name);
        d->setWidget(panel);
        addDockWidget(area, d);
    };
    trialPanel_ = new TrialPanel;
    dock(trialDock_, "trialDock", trialPanel_, Qt::LeftDockWidgetArea);
    taskPanel_ = new TaskPanel;
    dock(taskDock_, "taskDock", taskPanel_, Qt::RightDockWidgetArea);
    livePanel_ = new LivePanel;
    dock(liveDock_, "liveDock", livePanel_, Qt::BottomDockWidgetArea);
    resultsPanel_ = new ResultsPanel(*controller_);
    dock(resultsDock_, "resultsDock", resultsPanel_, Qt::RightDockWidgetArea);

    loading_ = new QProgressBar;
    loading_->setObjectName("loading");
    loading_->setRange(0, 0);  // busy: the load's length is not known
    loading_->setMaximumWidth(160);
    loading_->hide();
    statusBar()->addPermanentWidget(loading_);

    MenuHandlers h;
    h.openScene = [this] { openSceneFile(); };
    h.importPart = [this] { importPart(); };
    h.openGrasp = [this] { chooseRecordedGrasp(); };
    h.database = [this] { desk_->chooseDatabase(); };
    h.lrs = [this] { desk_->chooseLrs(); };
    h.exportRecords = [this] { desk_->exportRecords(); };
    h.quit = [this] { close(); };
    h.loadScene = [this](const QString& n) { loadScene(n); };
    h.language = [this](const QString& code) { setLanguage(code); };
    h.start = [this] { startTrial(); };
    h.stop = [this] { stopTrial(); };
    h.resetParts = [this] { resetParts(); };
    h.camera = [this](int i) { viewport_->setCamera(i); };
    h.overlaysChanged = [this] { applyOverlays(); };
    h.help = [this] { showHelp(this); };
    h.about = [this] { showAbout(this); };
    menus_ = new MainMenus(menuBar(), {trialDock_, taskDock_, liveDock_, resultsDock_},
                           std::move(h), this);

    DeskParts parts;
    parts.window = this;
    parts.controller = controller_.get();
    parts.trialPanel = trialPanel_;
    parts.resultsPanel = resultsPanel_;
    parts.livePanel = livePanel_;
    parts.menus = menus_;
    parts.message = [this](const QString& text, const QString& kind) { showMessage(text, kind); };
    parts.status = [this](const QString& text) { statusBar()->showMessage(text, 5000); };
    desk_ = new RecordsDesk(std::move(parts), this);
}

void MainWindow::connectPanels() {
    connect(controller_.get(), &TrialController::trialFinished, this, &MainWindow::onTrialFinished);
    connect(controller_.get(), &TrialController::notice, this,
            [this](const QString& text) { showMessage(text, "info"); });
    connect(loader_, &SceneLoader::loaded, this, &MainWindow::sceneLoaded);
    connect(&liveTimer_, &QTimer::timeout, this, [this] {
        livePanel_->refresh(*controller_, viewport_->renderRate());
        taskPanel_->refresh(*controller_);
    });
    connect(viewport_, &Viewport::ticked, this, [this] { resultsPanel_->replay().follow(); });

    connect(trialPanel_, &TrialPanel::sceneChosen, this,
            [this](const QString& s) { loadScene(s); });
    connect(trialPanel_, &TrialPanel::taskChosen, this, &MainWindow::onTaskChosen);
    connect(trialPanel_, &TrialPanel::traineeChosen, desk_, &RecordsDesk::onTraineeChosen);
    connect(trialPanel_, &TrialPanel::methodChosen, this, &MainWindow::onMethodChosen);
    connect(trialPanel_, &TrialPanel::inputChosen, this, &MainWindow::onInputChosen);
    connect(trialPanel_, &TrialPanel::seedChanged, this, [this] {
        if (controller_->input() == InputKind::Script) onInputChosen();
    });
    connect(trialPanel_, &TrialPanel::speedChosen, this,
            [this] { controller_->setSpeed(trialPanel_->speed()); });
    connect(trialPanel_, &TrialPanel::startClicked, this, &MainWindow::startTrial);
    connect(trialPanel_, &TrialPanel::stopClicked, this, &MainWindow::stopTrial);

    connect(resultsPanel_, &ResultsPanel::signInClicked, desk_, &RecordsDesk::signInTrainer);
    connect(resultsPanel_, &ResultsPanel::exportClicked, desk_, &RecordsDesk::exportRecords);
    connect(resultsPanel_, &ResultsPanel::problem, this,
            [this](const QString& text) { showMessage(text, "error"); });
    connect(&resultsPanel_->replay(), &ReplayPanel::replayClicked, this,
            &MainWindow::replaySelected);
}

void MainWindow::retranslate() {
    setWindowTitle(tr("HandsOn — assembly training"));
    trialDock_->setWindowTitle(tr("Trial"));
    taskDock_->setWindowTitle(tr("Task"));
    liveDock_->setWindowTitle(tr("Live"));
    resultsDock_->setWindowTitle(tr("Results"));
    trialPanel_->retranslate();
    livePanel_->retranslate();
    resultsPanel_->retranslate(desk_->session().trainerName());
    menus_->retranslate();
    desk_->refreshResults();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) retranslate();
    QMainWindow::changeEvent(event);
}

void MainWindow::setLanguage(const QString& code) {
    qApp->removeTranslator(&translator_);
    qApp->removeTranslator(&qtTranslator_);
    language_ = code == "zh_CN" ? "zh_CN" : "en";
    if (language_ == "zh_CN") {
        if (translator_.load(":/i18n/handson_zh_CN.qm")) qApp->installTranslator(&translator_);
        if (qtTranslator_.load("qtbase_zh_CN",
                               QLibraryInfo::location(QLibraryInfo::TranslationsPath)))
            qApp->installTranslator(&qtTranslator_);
    }
    retranslate();
    AppSettings::saveLanguage(language_);
}

// --- settings ------------------------------------------------------------------------------

void MainWindow::restoreSettings(const LaunchOptions& options) {
    const AppSettings s = AppSettings::load();
    restoreGeometry(s.geometry);
    if (!s.windowState.isEmpty()) {
        restoreState(s.windowState);
    } else {
        tabifyDockWidget(taskDock_, resultsDock_);
        taskDock_->raise();
    }
    trialPanel_->selectMethod(s.method);
    trialPanel_->selectSpeed(s.speed);
    controller_->setMethod(methodFromName(trialPanel_->method().toStdString()));
    controller_->setSpeed(trialPanel_->speed());
    trialPanel_->setTraineeText(s.trainee);
    menus_->setOverlays(s.overlaySet());
    applyOverlays();
    viewport_->setCamera(s.camera);

    const QString lang = options.language.isEmpty() ? s.language : options.language;
    if (lang != "en") setLanguage(lang);

    const QString input = options.input;
    if (input == "desktop" || input == "script" || input == "leap" || input == "openxr") {
        trialPanel_->selectInput(input);
    } else if (!input.isEmpty()) {
        trialPanel_->selectInput("recording");
        trialPanel_->setRecording(input);
    }

    desk_->open(options.database.isEmpty() ? s.database : options.database, s);

    // a recorded grasp brings its own scene (the input given, or the last session's scene)
    const QString scene = options.scene.isEmpty() ? s.scene : options.scene;
    if (!input.isEmpty() && isHandObjectRecording(input.toStdString())) {
        openRecordedGrasp(input);
    } else if (options.scene.isEmpty() && isHandObjectRecording(scene.toStdString())) {
        openRecordedGrasp(scene);
    } else {
        loadScene(scene, options.task.isEmpty() ? s.task : options.task);
    }
}

void MainWindow::saveSettings() {
    AppSettings s;
    s.geometry = saveGeometry();
    s.windowState = saveState();
    s.scene = AppSettings::sceneKey(controller_->scene());
    s.task = qs(controller_->task());
    s.method = trialPanel_->method();
    s.speed = trialPanel_->speed();
    s.trainee = trialPanel_->trainee();
    s.overlays = qs(viewport_->view().overlays().names());
    s.camera = viewport_->camera();
    s.language = language_;
    s.database = desk_->url();
    s.save();
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (controller_->trialRunning() && controller_->input() != InputKind::Replay && isVisible()) {
        const auto answer = QMessageBox::question(
            this, tr("A trial is running"),
            tr("Quit and drop the trial that is running? It will not be saved."));
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
    }
    saveSettings();
    event->accept();
}

// --- records (RecordsDesk) ---------------------------------------------------------------

records::Records* MainWindow::records() {
    return desk_->records();
}
QuestionnaireDialog* MainWindow::questionnaire() const {
    return desk_->questionnaire();
}
int MainWindow::resultRows() const {
    return resultsPanel_->rows();
}
bool MainWindow::exportTo(const QString& dir, bool pseudonymise) {
    return desk_->exportTo(dir, pseudonymise);
}
bool MainWindow::exporting() const {
    return desk_->exporting();
}
void MainWindow::setLrs(const QString& url, const QString& key, const QString& secret) {
    desk_->setLrs(url, key, secret);
}
QString MainWindow::xapiStatusText() const {
    return desk_->xapiStatusText();
}
bool MainWindow::xapiBusy() const {
    return desk_->xapiBusy();
}

// --- messages ------------------------------------------------------------------------------

void MainWindow::showMessage(const QString& text, const QString& kind) {
    messageBar_->show(text, kind);
    statusBar()->showMessage(text.left(120), 8000);
}
void MainWindow::clearMessage() {
    messageBar_->clear();
}
QString MainWindow::messageText() const {
    return messageBar_->text();
}
QString MainWindow::messageKind() const {
    return messageBar_->kind();
}

// --- scenes --------------------------------------------------------------------------------

bool MainWindow::loadScene(const QString& nameOrFile, const QString& task) {
    const std::string name = nameOrFile.toStdString();
    return startLoad([name] { return findScene(name); }, task, nameOrFile);
}

bool MainWindow::startLoad(std::function<SceneDescription()> make, const QString& task,
                           const QString& what) {
    if (loader_->busy()) {
        showMessage(tr("A scene is still loading."), "info");
        return false;
    }
    if (controller_->trialRunning()) controller_->abortTrial();
    loading_->show();
    viewport_->setLoading(true);
    statusBar()->showMessage(tr("Loading %1…").arg(what));
    loader_->start(std::move(make), task.toStdString());
    return true;
}

void MainWindow::importPart() {
    if (controller_->scene().name.empty()) return;
    if (const auto part = choosePartFile(this)) importPartFile(part->first, part->second);
}

bool MainWindow::importPartFile(const QString& file, double unit) {
    const std::string path = QFileInfo(file).absoluteFilePath().toStdString();
    return startLoad(withImportedPart(controller_->scene(), path, unit), qs(controller_->task()),
                     file);
}

void MainWindow::resetParts() {
    if (controller_->trialRunning()) {
        if (isVisible() &&
            QMessageBox::question(this, tr("A trial is running"),
                                  tr("End the trial that is running (it will not be saved) and "
                                     "put the parts back?")) != QMessageBox::Yes)
            return;
        controller_->abortTrial();
    }
    controller_->resetScene();
    viewport_->markDirty();
    statusBar()->showMessage(tr("The parts are back where the scene has them."), 4000);
}

void MainWindow::chooseRecordedGrasp() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a recorded grasp"), {},
                                                      tr("Hand-object recordings (*.json)"));
    if (!file.isEmpty()) openRecordedGrasp(file);
}

bool MainWindow::openRecordedGrasp(const QString& file) {
    const std::string path = QFileInfo(file).absoluteFilePath().toStdString();
    if (!startLoad([path] { return graspreplay::sceneOf(path); }, {}, file)) return false;
    pendingRecording_ = qs(path);
    return true;
}

bool MainWindow::sceneLoading() const {
    return loader_->busy();
}

QString MainWindow::sceneName() const {
    return qs(controller_->scene().name);
}

void MainWindow::sceneLoaded(const std::shared_ptr<LoadedScene>& loaded) {
    loading_->hide();
    viewport_->setLoading(false);
    statusBar()->clearMessage();
    const QString recording = std::exchange(pendingRecording_, QString());
    if (!loaded->error.isEmpty()) {
        showMessage(tr("The scene cannot be loaded: %1").arg(loaded->error), "error");
        return;
    }
    clearMessage();
    try {
        controller_->setScene(loaded->scene, loaded->task);  // keeps the input
    } catch (const std::exception& e) {
        showMessage(tr("The scene cannot be shown: %1").arg(qs(e.what())), "error");
        return;
    }
    loaded->warm.reset();
    trialPanel_->showScene(qs(loaded->scene.name), qs(loaded->scene.title), qs(loaded->scene.file));
    fillTasks();
    if (!recording.isEmpty()) {
        // a recorded grasp: its hand is the input
        trialPanel_->selectInput("recording");
        trialPanel_->setRecording(recording);
        onInputChosen();
        inputApplied_ = true;
    } else if (!inputApplied_) {
        onInputChosen();  // the first scene: the input chosen at start
        inputApplied_ = true;
    } else {
        // the controller may have fallen back to the desktop hand (no script for this task)
        const char* const kinds[] = {"desktop", "script", "recording", "", "leap", "openxr"};
        trialPanel_->selectInput(kinds[static_cast<int>(controller_->input())]);
    }
    viewport_->setCamera(viewport_->camera());  // the view itself follows the new run
    viewport_->markDirty();
    statusBar()->showMessage(tr("%1 loaded").arg(qs(loaded->scene.title)), 4000);
}

void MainWindow::fillTasks() {
    trialPanel_->setTasks(controller_->scene().tasks, controller_->task());
}

void MainWindow::openSceneFile() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a scene file"), QString(),
                                                      tr("HandsOn scenes (*.json)"));
    if (!file.isEmpty()) loadScene(file);
}

// --- the trial's choices -------------------------------------------------------------------

void MainWindow::onTaskChosen() {
    try {
        controller_->setTask(trialPanel_->task().toStdString());
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
    }
}

void MainWindow::onMethodChosen() {
    try {
        controller_->setMethod(methodFromName(trialPanel_->method().toStdString()));
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
    }
    desk_->onTraineeChosen();
}

void MainWindow::onInputChosen() {
    const QString kind = trialPanel_->input();
    try {
        if (kind == "desktop") {
            controller_->setInput(InputKind::Desktop);
            viewport_->focus();
        } else if (kind == "script") {
            controller_->setInput(InputKind::Script, {}, trialPanel_->seed());
        } else if (kind == "leap") {
            controller_->setInput(InputKind::Leap);
        } else if (kind == "openxr") {
            controller_->setInput(InputKind::OpenXr);
        } else {
            QString file = trialPanel_->takeRecording();
            if (file.isEmpty()) {
                file = QFileDialog::getOpenFileName(
                    this, tr("Play a recording"), QString(),
                    tr("Hand recordings (*.jsonl *.json.lz *.lz);;All files (*)"));
            }
            if (file.isEmpty()) {
                trialPanel_->selectInput("desktop");
                controller_->setInput(InputKind::Desktop);
                return;
            }
            controller_->setInput(InputKind::Recording, file);
        }
    } catch (const std::exception& e) {
        showMessage(tr("This input cannot be used: %1").arg(qs(e.what())), "error");
        trialPanel_->selectInput("desktop");
        try {
            controller_->setInput(InputKind::Desktop);
        } catch (const std::exception&) {
        }
    }
}

// --- trials --------------------------------------------------------------------------------

void MainWindow::startTrial() {
    if (sceneLoading()) return;
    if (desk_->records() && trialPanel_->trainee().isEmpty()) {
        showMessage(tr("Type or choose the trainee's name first."), "error");
        trialPanel_->focusTrainee();
        return;
    }
    desk_->onTraineeChosen();
    if (controller_->input() == InputKind::Replay) {
        // a replay took the replayed trial's method (and ablation): the trial is the panel's
        onMethodChosen();
        onInputChosen();
    }
    try {
        controller_->startTrial();
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
        return;
    }
    startedAt_ = qs(records::utcNow());
    clearMessage();
    taskPanel_->clearOutcome();
    trialPanel_->setTrialRunning(true);
    viewport_->focus();
}

void MainWindow::stopTrial() {
    controller_->abortTrial();
    showMessage(tr("The trial was stopped; it is not saved."), "info");
    trialPanel_->setTrialRunning(false);
}

void MainWindow::onTrialFinished(const TrialReport& report, const records::StoredInput& input) {
    trialPanel_->setTrialRunning(false);
    QString text = TaskPanel::outcomeText(report);
    taskPanel_->showOutcome(text, report.success);
    RecordsSession& session = desk_->session();
    if (!session.records() || !session.trainee()) {
        showMessage(text + " " + tr("(Not saved: the records are not available.)"),
                    report.success ? "success" : "error");
        return;
    }
    const QString kind = report.success ? "success" : "error";
    showMessage(text, kind);
    const auto saved = [this, text, kind](const QString& more, const QString& error) {
        if (!error.isEmpty()) {
            showMessage(text + " " + tr("The trial could not be saved: %1").arg(error), "error");
            return;
        }
        if (!more.isEmpty()) showMessage(text + " " + more, kind);
        desk_->askQuestionnaire();
    };
    try {
        desk_->saveTrial(report, input, startedAt_, saved);  // on the records' saving thread
    } catch (const std::exception& e) {
        saved({}, qs(e.what()));
    }
}

void MainWindow::replaySelected() {
    const std::string id = resultsPanel_->selectedTrial();
    if (id.empty() || !desk_->records()) {
        showMessage(tr("Choose a trial in the list to replay it."), "info");
        return;
    }
    try {
        const auto trial = desk_->session().trial(id);
        if (!trial) throw std::runtime_error("the trial is gone");
        controller_->prepareReplay(*trial);
        fillTasks();
        resultsPanel_->replay().begin(controller_->inputDuration());
        controller_->startTrial();
        showMessage(tr("Replaying trial %1 of %2 (%3).")
                        .arg(trial->trialNumber)
                        .arg(qs(trial->task), qs(trial->method)),
                    "info");
    } catch (const std::exception& e) {
        showMessage(tr("This trial cannot be replayed: %1").arg(qs(e.what())), "error");
    }
}

// --- the view and help ---------------------------------------------------------------------

double MainWindow::renderRate() const {
    return viewport_->renderRate();
}

view::SceneView& MainWindow::sceneView() {
    return viewport_->view();
}

void MainWindow::applyOverlays() {
    viewport_->setOverlays(menus_->overlays());
}

}  // namespace handson::gui
