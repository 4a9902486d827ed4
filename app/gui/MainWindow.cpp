#include "MainWindow.h"

#include <handson/devices/HandObjectRecording.h>
#include <handson/graspreplay/GraspReplay.h>
#include <handson/records/Database.h>
#include <handson/records/Export.h>
#include <handson/scenes/CadImport.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/view/SceneView.h>
#include <handson/xapi/Lrs.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <vtkVersion.h>

#include <algorithm>
#include <utility>

#include "AppSettings.h"
#include "Dialogs.h"
#include "LivePanel.h"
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
    : QMainWindow(parent),
      controller_(std::make_unique<TrialController>()),
      session_(std::make_unique<RecordsSession>()) {
    setObjectName("mainWindow");
    initTranslationResources();
    buildUi();
    buildMenus();
    connectPanels();
    restoreSettings(options);
    retranslate();
    liveTimer_.start(200);
    livePanel_->startUsbScan();
}

MainWindow::~MainWindow() {
    // the view, the panels and their timers refer to the controller and the records, which go
    // with this class's members: they go first (QWidget's own destructor would still send them
    // events, the view's filter among them, after the controller is gone; found by ASan)
    liveTimer_.stop();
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
    auto* bar = new QFrame;
    bar->setObjectName("messageBar");
    auto* barLayout = new QHBoxLayout(bar);
    barLayout->setContentsMargins(8, 4, 8, 4);
    message_ = new QLabel;
    message_->setObjectName("message");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* close = new QPushButton("×");
    close->setFlat(true);
    close->setFixedWidth(28);
    connect(close, &QPushButton::clicked, this, &MainWindow::clearMessage);
    barLayout->addWidget(message_, 1);
    barLayout->addWidget(close);
    bar->hide();
    layout->addWidget(bar);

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
}

void MainWindow::buildMenus() {
    fileMenu_ = menuBar()->addMenu("");
    openAction_ = fileMenu_->addAction("", this, &MainWindow::openSceneFile, QKeySequence::Open);
    importAction_ = fileMenu_->addAction("", this, &MainWindow::importPart, QKeySequence("Ctrl+I"));
    graspAction_ =
        fileMenu_->addAction("", this, &MainWindow::chooseRecordedGrasp, QKeySequence("Ctrl+G"));
    databaseAction_ = fileMenu_->addAction("", this, &MainWindow::chooseDatabase);
    lrsAction_ = fileMenu_->addAction("", this, &MainWindow::chooseLrs);
    exportAction_ =
        fileMenu_->addAction("", this, &MainWindow::exportRecords, QKeySequence("Ctrl+E"));
    fileMenu_->addSeparator();
    quitAction_ = fileMenu_->addAction("", this, &QWidget::close, QKeySequence::Quit);

    sceneMenu_ = menuBar()->addMenu("");
    for (const std::string& name : builtInScenes()) {
        sceneMenu_->addAction(qs(name), this, [this, n = qs(name)] { loadScene(n); });
    }

    trialMenu_ = menuBar()->addMenu("");
    startAction_ = trialMenu_->addAction("", this, &MainWindow::startTrial, QKeySequence("F5"));
    stopAction_ = trialMenu_->addAction("", this, &MainWindow::stopTrial, QKeySequence("Shift+F5"));
    resetAction_ = trialMenu_->addAction("", this, &MainWindow::resetParts, QKeySequence("Ctrl+R"));

    viewMenu_ = menuBar()->addMenu("");
    for (int i = 0; i < 3; ++i) {
        cameraActions_[i] = viewMenu_->addAction(
            "", this, [this, i] { viewport_->setCamera(i); },
            QKeySequence(QString("Ctrl+%1").arg(i + 1)));
    }
    viewMenu_->addSeparator();
    overlayMenu_ = viewMenu_->addMenu("");
    const char* shortcuts[5] = {"Ctrl+Shift+P", "Ctrl+Shift+B", "Ctrl+Shift+C", "Ctrl+Shift+G",
                                "Ctrl+Shift+O"};
    for (int i = 0; i < 5; ++i) {
        overlayActions_[i] = overlayMenu_->addAction("");
        overlayActions_[i]->setCheckable(true);
        overlayActions_[i]->setShortcut(QKeySequence(shortcuts[i]));
        connect(overlayActions_[i], &QAction::toggled, this, &MainWindow::applyOverlays);
    }
    viewMenu_->addSeparator();
    viewMenu_->addAction(trialDock_->toggleViewAction());
    viewMenu_->addAction(taskDock_->toggleViewAction());
    viewMenu_->addAction(liveDock_->toggleViewAction());
    viewMenu_->addAction(resultsDock_->toggleViewAction());

    languageMenu_ = menuBar()->addMenu("");
    languageMenu_->addAction("English", this, [this] { setLanguage("en"); });
    languageMenu_->addAction("简体中文", this, [this] { setLanguage("zh_CN"); });

    helpMenu_ = menuBar()->addMenu("");
    helpAction_ = helpMenu_->addAction("", this, &MainWindow::showHelp, QKeySequence::HelpContents);
    aboutAction_ = helpMenu_->addAction("", this, &MainWindow::showAbout);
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
    connect(trialPanel_, &TrialPanel::traineeChosen, this, &MainWindow::onTraineeChosen);
    connect(trialPanel_, &TrialPanel::methodChosen, this, &MainWindow::onMethodChosen);
    connect(trialPanel_, &TrialPanel::inputChosen, this, &MainWindow::onInputChosen);
    connect(trialPanel_, &TrialPanel::seedChanged, this, [this] {
        if (controller_->input() == InputKind::Script) onInputChosen();
    });
    connect(trialPanel_, &TrialPanel::speedChosen, this,
            [this] { controller_->setSpeed(trialPanel_->speed()); });
    connect(trialPanel_, &TrialPanel::startClicked, this, &MainWindow::startTrial);
    connect(trialPanel_, &TrialPanel::stopClicked, this, &MainWindow::stopTrial);

    connect(resultsPanel_, &ResultsPanel::signInClicked, this, &MainWindow::signInTrainer);
    connect(resultsPanel_, &ResultsPanel::exportClicked, this, &MainWindow::exportRecords);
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
    resultsPanel_->retranslate(session_->trainerName());
    fileMenu_->setTitle(tr("&File"));
    openAction_->setText(tr("&Open scene file…"));
    importAction_->setText(tr("&Import a part (STEP, IGES, STL, OBJ, PLY, PCD)…"));
    graspAction_->setText(tr("Open a recorded &grasp (hand and object)…"));
    databaseAction_->setText(tr("&Records database…"));
    lrsAction_->setText(tr("&Learning record store (xAPI)…"));
    exportAction_->setText(tr("&Export records…"));
    quitAction_->setText(tr("&Quit"));
    sceneMenu_->setTitle(tr("&Scene"));
    trialMenu_->setTitle(tr("&Trial"));
    startAction_->setText(tr("&Start"));
    stopAction_->setText(tr("S&top"));
    resetAction_->setText(tr("&Put the parts back"));
    viewMenu_->setTitle(tr("&View"));
    cameraActions_[0]->setText(tr("Trainee's view"));
    cameraActions_[1]->setText(tr("Overview"));
    cameraActions_[2]->setText(tr("Close-up on the current step"));
    overlayMenu_->setTitle(tr("Overlays"));
    const QString overlays[] = {tr("Skin particles"), tr("Bone capsules"),
                                tr("Contacts and normals"), tr("Grasp state of each part"),
                                tr("Opposing contact pair")};
    for (int i = 0; i < 5; ++i)
        overlayActions_[i]->setText(overlays[i]);
    languageMenu_->setTitle(tr("&Language"));
    helpMenu_->setTitle(tr("&Help"));
    helpAction_->setText(tr("Desktop hand and overlays"));
    aboutAction_->setText(tr("&About HandsOn"));
    refreshResults();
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
    const view::Overlays o = [&] {
        try {
            return view::Overlays::parse(s.overlays.toStdString());
        } catch (const std::invalid_argument&) {
            return view::Overlays{};
        }
    }();
    const bool on[5] = {o.particles, o.bones, o.contacts, o.graspState, o.graspPair};
    for (int i = 0; i < 5; ++i)
        overlayActions_[i]->setChecked(on[i]);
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

    dbUrl_ = options.database.isEmpty() ? s.database : options.database;
    openRecords(dbUrl_);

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
    // a built-in scene by name; a scene file or a recorded grasp by its file (found again)
    const SceneDescription& shown = controller_->scene();
    const std::vector<std::string> builtIn = builtInScenes();
    s.scene =
        std::find(builtIn.begin(), builtIn.end(), shown.name) != builtIn.end() || shown.file.empty()
            ? qs(shown.name)
            : qs(shown.file);
    s.task = qs(controller_->task());
    s.method = trialPanel_->method();
    s.speed = trialPanel_->speed();
    s.trainee = trialPanel_->trainee();
    s.overlays = qs(viewport_->view().overlays().names());
    s.camera = viewport_->camera();
    s.language = language_;
    s.database = dbUrl_;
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

// --- records -------------------------------------------------------------------------------

void MainWindow::openRecords(const QString& url) {
    try {
        session_->open(url.toStdString());
        trialPanel_->setTrainees({});
        if (session_->connected()) {
            std::vector<QString> names;
            for (const records::Trainee& t : session_->records()->trainees())
                names.push_back(qs(t.name));
            trialPanel_->setTrainees(names);
        } else {
            showMessage(tr("The records server %1 cannot be reached: trials are kept on this "
                           "workstation and sent when it is back.")
                            .arg(qs(session_->records()->url().redacted())),
                        "info");
        }
        trialPanel_->setTraineeText(AppSettings::savedTrainee());
    } catch (const std::exception& e) {
        showMessage(
            tr("The records cannot be opened, so trials will not be saved: %1").arg(qs(e.what())),
            "error");
    }
    openXapi();
}

// --- learning records (xAPI) ------------------------------------------------------------------

void MainWindow::openXapi() {
    xapi_.reset();
    const AppSettings s = AppSettings::load();
    xapi::LrsConfig base;
    base.endpoint = s.lrsUrl.toStdString();
    base.key = s.lrsKey.toStdString();
    base.secret = s.lrsSecret.toStdString();
    base.actor.kind =
        s.lrsActor == "mbox" ? xapi::ActorOptions::Kind::Mbox : xapi::ActorOptions::Kind::Account;
    base.actor.pseudonymise = s.lrsPseudonymise;
    base.timeoutS = 5.0;
    const xapi::LrsConfig config = xapi::lrsConfigFromEnvironment(base);
    if (config.endpoint.empty()) {
        showXapi();
        return;
    }
    try {
        const std::string db =
            dbUrl_.isEmpty() ? records::defaultDatabaseUrl() : dbUrl_.toStdString();
        xapi_ = std::make_unique<xapi::XapiSink>(config, xapi::defaultQueuePath(db));
        // what waited since the last session goes first
        const xapi::FlushResult r = xapi_->flush();
        showXapi(qs(r.error));
    } catch (const std::exception& e) {
        xapi_.reset();
        showXapi(qs(e.what()));
    }
}

void MainWindow::showXapi(const QString& problem) {
    if (!xapi_) {
        livePanel_->setXapiStatus(
            problem.isEmpty() ? tr("Learning records (xAPI): no LRS (File ▸ Learning record store)")
                              : tr("Learning records (xAPI): off: %1").arg(problem));
        return;
    }
    const xapi::QueueStatus st = xapi_->status();
    const QString lrs = qs(xapi::redactedEndpoint(xapi_->config().endpoint));
    QString text =
        st.waiting == 0
            ? tr("Learning records (xAPI): all sent to %1 (%2 trials)").arg(lrs).arg(st.trialsSent)
            : tr("Learning records (xAPI): %1 statements waiting for %2").arg(st.waiting).arg(lrs);
    if (st.refused > 0) text += " " + tr("(%1 refused by the LRS)").arg(st.refused);
    if (!problem.isEmpty()) text += ": " + problem;
    livePanel_->setXapiStatus(text);
}

QString MainWindow::xapiStatusText() const {
    const auto* label = livePanel_->findChild<QLabel*>("xapiStatus");
    return label ? label->text() : QString();
}

void MainWindow::setLrs(const QString& url, const QString& key, const QString& secret) {
    AppSettings s = AppSettings::load();
    s.lrsUrl = url.trimmed();
    s.lrsKey = key;
    s.lrsSecret = secret;
    s.saveLrs();
    openXapi();
}

void MainWindow::chooseLrs() {
    const AppSettings s = AppSettings::load();
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Learning record store (xAPI)"));
    auto* form = new QFormLayout(&dialog);
    auto* url = new QLineEdit(s.lrsUrl);
    url->setPlaceholderText("https://lrs.example.com/data/xAPI/");
    auto* key = new QLineEdit(s.lrsKey);
    auto* secret = new QLineEdit(s.lrsSecret);
    secret->setEchoMode(QLineEdit::Password);
    auto* actor = new QComboBox;
    actor->addItem(tr("an account on this workstation"), "account");
    actor->addItem(tr("the trainee's e-mail address (their name)"), "mbox");
    actor->setCurrentIndex(s.lrsActor == "mbox" ? 1 : 0);
    auto* pseudo = new QCheckBox(tr("send pseudonyms, not names"));
    pseudo->setChecked(s.lrsPseudonymise);
    form->addRow(tr("xAPI endpoint (empty: none)"), url);
    form->addRow(tr("Key"), key);
    form->addRow(tr("Secret"), secret);
    form->addRow(tr("The trainee as"), actor);
    form->addRow(pseudo);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) return;
    AppSettings changed = s;
    changed.lrsUrl = url->text().trimmed();
    changed.lrsKey = key->text();
    changed.lrsSecret = secret->text();
    changed.lrsActor = actor->currentData().toString();
    changed.lrsPseudonymise = pseudo->isChecked();
    changed.saveLrs();
    openXapi();
}

records::Records* MainWindow::records() {
    return session_->records();
}

void MainWindow::chooseDatabase() {
    bool ok = false;
    records::Records* r = session_->records();
    const QString current = r ? qs(r->url().redacted()) : dbUrl_;
    const QString url = QInputDialog::getText(
        this, tr("Records database"),
        tr("sqlite:PATH, or postgresql://USER:PASSWORD@HOST:PORT/DATABASE (empty: this "
           "workstation's file)"),
        QLineEdit::Normal, current.contains("***") ? QString() : current, &ok);
    if (!ok) return;
    dbUrl_ = url.trimmed();
    openRecords(dbUrl_);
    AppSettings::saveDatabase(dbUrl_);
    retranslate();
}

void MainWindow::onTraineeChosen() {
    const QString name = trialPanel_->trainee();
    if (!session_->records() || name.isEmpty()) {
        trialPanel_->setTrialNumber({});
        return;
    }
    try {
        if (session_->chooseTrainee(name.toStdString())) trialPanel_->addTrainee(name);
        const int n = session_->nextTrialNumber(controller_->scene().name, controller_->task(),
                                                controller_->method());
        trialPanel_->setTrialNumber(
            n > 0 ? tr("next: trial %1 of this task with this method").arg(n) : QString());
        refreshResults();
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
    }
}

void MainWindow::refreshResults() {
    exportAction_->setEnabled(session_->trainer().has_value());
    resultsPanel_->refresh(session_->records(), session_->trainer(), session_->trainee());
}

QuestionnaireDialog* MainWindow::questionnaire() const {
    return questionnaire_.data();
}

int MainWindow::resultRows() const {
    return resultsPanel_->rows();
}

void MainWindow::signInTrainer() {
    if (!session_->records()) return;
    TrainerDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted) return;
    try {
        if (session_->signIn(dialog.name().toStdString(), dialog.password().toStdString())) {
            showMessage(
                tr("Trainer account %1 created: the first of these records.").arg(dialog.name()),
                "success");
        }
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
        return;
    }
    retranslate();
    resultsPanel_->showSummary();
}

void MainWindow::exportRecords() {
    if (!session_->records() || !session_->trainer()) {
        showMessage(tr("Only a signed-in trainer may export."), "error");
        return;
    }
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export the records into"));
    if (dir.isEmpty()) return;
    const auto pick = QMessageBox::question(
        this, tr("Pseudonymise?"),
        tr("Replace trainee names by pseudonyms (for sharing outside the company)?"));
    exportTo(dir, pick == QMessageBox::Yes);
}

bool MainWindow::exportTo(const QString& dir, bool pseudonymise) {
    if (!session_->records() || !session_->trainer()) {
        showMessage(tr("Only a signed-in trainer may export."), "error");
        return false;
    }
    try {
        const records::ExportResult r =
            records::exportRecords(*session_->records(), *session_->trainer(), dir.toStdString(),
                                   records::ExportFormat::Csv, pseudonymise);
        showMessage(tr("Exported %1 trials into %2.").arg(r.trials).arg(dir), "success");
        return true;
    } catch (const std::exception& e) {
        showMessage(tr("The export failed: %1").arg(qs(e.what())), "error");
        return false;
    }
}

// --- messages ------------------------------------------------------------------------------

void MainWindow::showMessage(const QString& text, const QString& kind) {
    messageKind_ = kind;
    message_->setText(text);
    const char* style = kind == "error"     ? "background:#fbe3e1;color:#7a1712;"
                        : kind == "success" ? "background:#e1f5e4;color:#145c24;"
                                            : "background:#e3edfb;color:#173a7a;";
    message_->parentWidget()->setStyleSheet(QString("QFrame#messageBar{%1}").arg(style));
    message_->parentWidget()->show();
    statusBar()->showMessage(text.left(120), 8000);
}

void MainWindow::clearMessage() {
    message_->clear();
    messageKind_.clear();
    message_->parentWidget()->hide();
}

QString MainWindow::messageText() const {
    return message_->text();
}
QString MainWindow::messageKind() const {
    return messageKind_;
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
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Import a part"), QString(),
        tr("CAD parts, meshes and scans (*.step *.stp *.iges *.igs *.stl *.obj *.ply *.pcd);;"
           "All files (*)"));
    if (file.isEmpty()) return;
    // a STEP or IGES file says its own unit
    if (isCadFile(file.toStdString())) {
        importPartFile(file, 1.0);
        return;
    }
    bool ok = false;
    const QStringList units = {tr("millimetres"), tr("metres"), tr("inches")};
    const QString unit = QInputDialog::getItem(this, tr("Import a part"), tr("The file's unit:"),
                                               units, 0, false, &ok);
    if (!ok) return;
    importPartFile(file, unit == units[1] ? 1.0 : unit == units[2] ? 0.0254 : 0.001);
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
    const QString file =
        QFileDialog::getOpenFileName(this, tr("Open a recorded grasp"), QString(),
                                     tr("Hand-object recordings (*.json);;All files (*)"));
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
    onTraineeChosen();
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
    if (session_->records() && trialPanel_->trainee().isEmpty()) {
        showMessage(tr("Type or choose the trainee's name first."), "error");
        trialPanel_->focusTrainee();
        return;
    }
    onTraineeChosen();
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
    if (!session_->records() || !session_->trainee()) {
        showMessage(text + " " + tr("(Not saved: the records are not available.)"),
                    report.success ? "success" : "error");
        return;
    }
    try {
        const records::SaveResult saved =
            session_->saveTrial(report, input, startedAt_.toStdString());
        if (saved.where == records::SaveResult::Where::Queued)
            text += " " + tr("Saved on this workstation; it is sent when the records server is "
                             "back.");
        if (xapi_ && session_->lastSaved() && session_->trainee()) {
            const records::TrialRecord& t = *session_->lastSaved();
            std::string pseudonym;
            if (xapi_->config().actor.pseudonymise && session_->connected())
                pseudonym = session_->records()->pseudonymOf(t.traineeId);
            const xapi::FlushResult r =
                xapi_->send(t, *session_->trainee(), pseudonym, &controller_->scene());
            QString problem = qs(r.error);
            for (const std::string& why : r.refusals)
                problem += (problem.isEmpty() ? "" : "; ") + qs(why);
            showXapi(problem);
        }
    } catch (const std::exception& e) {
        showMessage(text + " " + tr("The trial could not be saved: %1").arg(qs(e.what())), "error");
        return;
    }
    showMessage(text, report.success ? "success" : "error");
    refreshResults();
    onTraineeChosen();
    questionnaire_ = new QuestionnaireDialog(this);
    questionnaire_->setAttribute(Qt::WA_DeleteOnClose);
    connect(questionnaire_, &QDialog::finished, this, &MainWindow::onQuestionnaireDone);
    questionnaire_->open();
}

void MainWindow::onQuestionnaireDone(int result) {
    if (result != QDialog::Accepted || !questionnaire_) return;
    if (!session_->canAnswer()) {
        showMessage(tr("The answers cannot be saved while the trial waits to be sent."), "info");
        return;
    }
    try {
        session_->saveAnswers(questionnaire_->answers());
        statusBar()->showMessage(tr("Thank you: the answers are saved."), 5000);
    } catch (const std::exception& e) {
        showMessage(tr("The answers could not be saved: %1").arg(qs(e.what())), "error");
    }
    refreshResults();
}

void MainWindow::replaySelected() {
    const std::string id = resultsPanel_->selectedTrial();
    if (id.empty() || !session_->records()) {
        showMessage(tr("Choose a trial in the list to replay it."), "info");
        return;
    }
    try {
        const auto trial = session_->trial(id);
        if (!trial) throw std::runtime_error("the trial is gone");
        if (trial->scene != controller_->scene().name) {
            controller_->setScene(findScene(trial->scene), trial->task);
            fillTasks();
        } else if (trial->task != controller_->task()) {
            controller_->setTask(trial->task);
        }
        controller_->setVariant(methodVariantFromName(trial->method));
        controller_->setInput(InputKind::Replay, {}, {}, &trial->input);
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
    view::Overlays o;
    o.particles = overlayActions_[0]->isChecked();
    o.bones = overlayActions_[1]->isChecked();
    o.contacts = overlayActions_[2]->isChecked();
    o.graspState = overlayActions_[3]->isChecked();
    o.graspPair = overlayActions_[4]->isChecked();
    viewport_->setOverlays(o);
}

void MainWindow::showHelp() {
    auto* dialog = new QDialog(this);
    dialog->setObjectName("help");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("HandsOn help"));
    auto* layout = new QVBoxLayout(dialog);
    auto* text = new QTextBrowser;
    text->setHtml(helpHtml());
    layout->addWidget(text);
    dialog->resize(640, 560);
    dialog->show();
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About HandsOn"),
        tr("<h3>HandsOn %1</h3><p>Assembly training with a physics-based virtual hand: a rigid "
           "capsule skeleton, a skinned mesh and physical particles on the skin, with an "
           "assisted grasp.</p><p>Qt %2 · VTK %3 · Eigen %4.%5.%6</p>")
            .arg(qs(records::appVersion()), qVersion(), vtkVersion::GetVTKVersion())
            .arg(EIGEN_WORLD_VERSION)
            .arg(EIGEN_MAJOR_VERSION)
            .arg(EIGEN_MINOR_VERSION));
}

}  // namespace handson::gui
