#include "MainWindow.h"

#include <handson/devices/DesktopHand.h>
#include <handson/devices/UsbDiscovery.h>
#include <handson/records/Export.h>
#include <handson/records/TrialData.h>
#include <handson/report/Report.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/view/SceneView.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDesktopServices>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFrame>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLabel>
#include <QLibraryInfo>
#include <QLineEdit>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QPainter>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtConcurrent/QtConcurrent>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkVersion.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "Dialogs.h"
#include "TrialController.h"

// the translations are a resource of this static library: registered by hand
static void initTranslationResources() {
    Q_INIT_RESOURCE(handson_i18n);
}

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

const char* const kMethods[] = {"ours", "physics", "gesture", "controller"};
const char* const kInputs[] = {"desktop", "script", "recording", "leap", "openxr"};
const double kSpeeds[] = {1.0, 2.0, 4.0, 8.0, 0.0};

std::optional<DesktopKey> desktopKey(int key) {
    switch (key) {
        case Qt::Key_A:
        case Qt::Key_Left:
            return DesktopKey::Left;
        case Qt::Key_D:
        case Qt::Key_Right:
            return DesktopKey::Right;
        case Qt::Key_W:
        case Qt::Key_Up:
            return DesktopKey::Up;
        case Qt::Key_S:
        case Qt::Key_Down:
            return DesktopKey::Down;
        case Qt::Key_PageUp:
            return DesktopKey::Farther;
        case Qt::Key_PageDown:
            return DesktopKey::Closer;
        case Qt::Key_Q:
            return DesktopKey::YawLeft;
        case Qt::Key_E:
            return DesktopKey::YawRight;
        case Qt::Key_R:
            return DesktopKey::PitchUp;
        case Qt::Key_F:
            return DesktopKey::PitchDown;
        case Qt::Key_Z:
            return DesktopKey::RollLeft;
        case Qt::Key_C:
            return DesktopKey::RollRight;
        case Qt::Key_Space:
            return DesktopKey::Grip;
        case Qt::Key_Shift:
            return DesktopKey::Pinch;
        case Qt::Key_G:
            return DesktopKey::LockGrip;
        case Qt::Key_H:
            return DesktopKey::SwitchHand;
        case Qt::Key_Backspace:
            return DesktopKey::Reset;
        default:
            return std::nullopt;
    }
}

}  // namespace

struct MainWindow::Loaded {
    SceneDescription scene;
    std::string task;
    std::unique_ptr<TrialRun> warm;  ///< built in the background: its part models stay cached
    QString error;
};

MainWindow::MainWindow(const LaunchOptions& options, QWidget* parent)
    : QMainWindow(parent),
      controller_(std::make_unique<TrialController>()),
      view_(std::make_unique<view::SceneView>()) {
    setObjectName("mainWindow");
    initTranslationResources();
    buildUi();
    buildMenus();
    restoreSettings(options);
    retranslate();

    connect(controller_.get(), &TrialController::advanced, this, [this] { viewDirty_ = true; });
    connect(controller_.get(), &TrialController::trialFinished, this, &MainWindow::onTrialFinished);
    connect(controller_.get(), &TrialController::notice, this,
            [this](const QString& text) { showMessage(text, "info"); });
    connect(&loader_, &QFutureWatcher<std::shared_ptr<Loaded>>::finished, this,
            &MainWindow::sceneLoaded);
    connect(&renderTimer_, &QTimer::timeout, this, &MainWindow::renderFrame);
    connect(&liveTimer_, &QTimer::timeout, this, [this] {
        refreshLive();
        refreshTaskPanel();
    });
    renderTimer_.start(16);
    liveTimer_.start(200);

    // what is on USB, once, without holding up the window
    auto* usb = new QFutureWatcher<UsbScan>(this);
    connect(usb, &QFutureWatcher<UsbScan>::finished, this, [this, usb] {
        const UsbScan scan = usb->result();
        QString text;
        if (!scan.available) {
            text = tr("USB: cannot be read (%1)").arg(qs(scan.unavailableReason));
        } else if (scan.trackers.empty()) {
            text = tr("USB: no hand tracker attached (%1 devices)").arg(scan.devices.size());
        } else {
            QStringList names;
            for (const RecognisedTracker& t : scan.trackers)
                names << qs(t.name);
            text =
                tr("USB: %1 (suggested input: %2)").arg(names.join(", "), qs(scan.suggestedSource));
        }
        device_->setProperty("usb", text);
        usb->deleteLater();
    });
    usb->setFuture(QtConcurrent::run([] { return scanUsb(); }));
}

MainWindow::~MainWindow() {
    loader_.waitForFinished();
    renderTimer_.stop();
}

// --- building ------------------------------------------------------------------------------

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
    messageClose_ = new QPushButton("×");
    messageClose_->setFlat(true);
    messageClose_->setFixedWidth(28);
    connect(messageClose_, &QPushButton::clicked, this, &MainWindow::clearMessage);
    barLayout->addWidget(message_, 1);
    barLayout->addWidget(messageClose_);
    bar->hide();
    layout->addWidget(bar);

    vtkWidget_ = new QVTKOpenGLNativeWidget;
    vtkWidget_->setObjectName("sceneView");
    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkWidget_->setRenderWindow(window);
    window->AddRenderer(view_->renderer());
    vtkWidget_->setFocusPolicy(Qt::StrongFocus);
    vtkWidget_->setMouseTracking(true);
    vtkWidget_->installEventFilter(this);
    vtkWidget_->setMinimumSize(480, 320);
    layout->addWidget(vtkWidget_, 1);
    setCentralWidget(central);

    // the trial: scene, task, trainee, method, input
    trialDock_ = new QDockWidget(this);
    trialDock_->setObjectName("trialDock");
    auto* trialPanel = new QWidget;
    auto* form = new QFormLayout(trialPanel);
    sceneBox_ = new QComboBox;
    sceneBox_->setObjectName("sceneBox");
    for (const std::string& name : builtInScenes())
        sceneBox_->addItem(qs(name), qs(name));
    connect(sceneBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int i) { loadScene(sceneBox_->itemData(i).toString()); });
    taskBox_ = new QComboBox;
    taskBox_->setObjectName("taskBox");
    connect(taskBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int) { onTaskChosen(); });
    traineeBox_ = new QComboBox;
    traineeBox_->setObjectName("traineeBox");
    traineeBox_->setEditable(true);
    traineeBox_->setInsertPolicy(QComboBox::NoInsert);
    connect(traineeBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int) { onTraineeChosen(); });
    trialNumber_ = new QLabel;
    trialNumber_->setObjectName("trialNumber");
    methodBox_ = new QComboBox;
    methodBox_->setObjectName("methodBox");
    for (const char* m : kMethods)
        methodBox_->addItem(m, QString(m));
    connect(methodBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int) { onMethodChosen(); });
    inputBox_ = new QComboBox;
    inputBox_->setObjectName("inputBox");
    for (const char* m : kInputs)
        inputBox_->addItem(m, QString(m));
    connect(inputBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int) { onInputChosen(); });
    seedBox_ = new QSpinBox;
    seedBox_->setObjectName("seedBox");
    seedBox_->setRange(0, 100000);
    seedBox_->setSpecialValueText("—");
    connect(seedBox_, QOverload<int>::of(&QSpinBox::valueChanged), this, [this] {
        if (controller_->input() == InputKind::Script) onInputChosen();
    });
    speedBox_ = new QComboBox;
    speedBox_->setObjectName("speedBox");
    for (double s : kSpeeds)
        speedBox_->addItem("", s);
    connect(speedBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int) { onSpeedChosen(); });
    startButton_ = new QPushButton;
    startButton_->setObjectName("startButton");
    connect(startButton_, &QPushButton::clicked, this, &MainWindow::startTrial);
    stopButton_ = new QPushButton;
    stopButton_->setObjectName("stopButton");
    stopButton_->setEnabled(false);
    connect(stopButton_, &QPushButton::clicked, this, &MainWindow::stopTrial);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(startButton_);
    buttons->addWidget(stopButton_);
    form->addRow("scene", sceneBox_);
    form->addRow("task", taskBox_);
    form->addRow("trainee", traineeBox_);
    form->addRow("", trialNumber_);
    form->addRow("method", methodBox_);
    form->addRow("input", inputBox_);
    form->addRow("seed", seedBox_);
    form->addRow("speed", speedBox_);
    form->addRow(buttons);
    trialDock_->setWidget(trialPanel);
    addDockWidget(Qt::LeftDockWidgetArea, trialDock_);

    // the task: instruction, steps, timer, outcome
    taskDock_ = new QDockWidget(this);
    taskDock_->setObjectName("taskDock");
    auto* taskPanel = new QWidget;
    auto* taskLayout = new QVBoxLayout(taskPanel);
    instruction_ = new QLabel;
    instruction_->setObjectName("instruction");
    instruction_->setWordWrap(true);
    QFont big = instruction_->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    instruction_->setFont(big);
    steps_ = new QListWidget;
    steps_->setObjectName("steps");
    timer_ = new QLabel;
    timer_->setObjectName("timer");
    timer_->setFont(big);
    outcome_ = new QLabel;
    outcome_->setObjectName("outcome");
    outcome_->setWordWrap(true);
    outcome_->setFont(big);
    taskLayout->addWidget(instruction_);
    taskLayout->addWidget(steps_, 1);
    taskLayout->addWidget(timer_);
    taskLayout->addWidget(outcome_);
    taskDock_->setWidget(taskPanel);
    addDockWidget(Qt::RightDockWidgetArea, taskDock_);

    // live figures and the device
    liveDock_ = new QDockWidget(this);
    liveDock_->setObjectName("liveDock");
    auto* livePanel = new QWidget;
    auto* liveLayout = new QVBoxLayout(livePanel);
    live_ = new QLabel;
    live_->setObjectName("live");
    device_ = new QLabel;
    device_->setObjectName("device");
    device_->setWordWrap(true);
    keys_ = new QLabel;
    keys_->setObjectName("keys");
    keys_->setWordWrap(true);
    liveLayout->addWidget(live_);
    liveLayout->addWidget(device_);
    liveLayout->addWidget(keys_);
    liveDock_->setWidget(livePanel);
    livePanel->setMaximumHeight(120);
    liveLayout->setSpacing(2);
    addDockWidget(Qt::BottomDockWidgetArea, liveDock_);

    // results and replay
    resultsDock_ = new QDockWidget(this);
    resultsDock_->setObjectName("resultsDock");
    resultsTabs_ = new QTabWidget;
    resultsTabs_->setObjectName("resultsTabs");
    auto* trialsPage = new QWidget;
    auto* trialsLayout = new QVBoxLayout(trialsPage);
    trialsTable_ = new QTableWidget(0, 7);
    trialsTable_->setObjectName("trialsTable");
    trialsTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    trialsTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    trialsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    trialsTable_->horizontalHeader()->setStretchLastSection(true);
    trialsTable_->verticalHeader()->hide();
    trialsLayout->addWidget(trialsTable_, 1);
    auto* replayRow = new QHBoxLayout;
    replayButton_ = new QPushButton;
    replayButton_->setObjectName("replayButton");
    connect(replayButton_, &QPushButton::clicked, this, &MainWindow::replaySelected);
    pauseButton_ = new QPushButton;
    pauseButton_->setObjectName("pauseButton");
    pauseButton_->setCheckable(true);
    connect(pauseButton_, &QPushButton::toggled, this,
            [this](bool on) { controller_->setPaused(on); });
    seekSlider_ = new QSlider(Qt::Horizontal);
    seekSlider_->setObjectName("seekSlider");
    seekSlider_->setRange(0, 0);
    connect(seekSlider_, &QSlider::sliderReleased, this, [this] {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        controller_->seek(seekSlider_->value() / 10.0);
        QApplication::restoreOverrideCursor();
    });
    replayRow->addWidget(replayButton_);
    replayRow->addWidget(pauseButton_);
    replayRow->addWidget(seekSlider_, 1);
    trialsLayout->addLayout(replayRow);
    resultsTabs_->addTab(trialsPage, "");
    auto* summaryPage = new QWidget;
    auto* summaryLayout = new QVBoxLayout(summaryPage);
    auto* trainerRow = new QHBoxLayout;
    signInButton_ = new QPushButton;
    signInButton_->setObjectName("signInButton");
    connect(signInButton_, &QPushButton::clicked, this, &MainWindow::signInTrainer);
    exportButton_ = new QPushButton;
    exportButton_->setObjectName("exportButton");
    connect(exportButton_, &QPushButton::clicked, this, &MainWindow::exportRecords);
    trainerRow->addWidget(signInButton_);
    trainerRow->addWidget(exportButton_);
    trainerRow->addStretch(1);
    summaryLayout->addLayout(trainerRow);
    summaryTable_ = new QTableWidget(0, 7);
    summaryTable_->setObjectName("summaryTable");
    summaryTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summaryTable_->verticalHeader()->hide();
    summaryLayout->addWidget(summaryTable_, 1);
    chart_ = new QLabel;
    chart_->setObjectName("chart");
    chart_->setAlignment(Qt::AlignCenter);
    auto* scroll = new QScrollArea;
    scroll->setWidget(chart_);
    scroll->setWidgetResizable(true);
    scroll->setMinimumHeight(160);
    summaryLayout->addWidget(scroll, 1);
    resultsTabs_->addTab(summaryPage, "");
    resultsDock_->setWidget(resultsTabs_);
    addDockWidget(Qt::RightDockWidgetArea, resultsDock_);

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
    databaseAction_ = fileMenu_->addAction("", this, &MainWindow::chooseDatabase);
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

    viewMenu_ = menuBar()->addMenu("");
    for (int i = 0; i < 3; ++i) {
        cameraActions_[i] = viewMenu_->addAction(
            "", this, [this, i] { setCamera(i); }, QKeySequence(QString("Ctrl+%1").arg(i + 1)));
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
    englishAction_ = languageMenu_->addAction("English", this, [this] { setLanguage("en"); });
    chineseAction_ = languageMenu_->addAction("简体中文", this, [this] { setLanguage("zh_CN"); });

    helpMenu_ = menuBar()->addMenu("");
    helpAction_ = helpMenu_->addAction("", this, &MainWindow::showHelp, QKeySequence::HelpContents);
    aboutAction_ = helpMenu_->addAction("", this, &MainWindow::showAbout);
}

void MainWindow::retranslate() {
    setWindowTitle(tr("HandsOn — assembly training"));
    trialDock_->setWindowTitle(tr("Trial"));
    taskDock_->setWindowTitle(tr("Task"));
    liveDock_->setWindowTitle(tr("Live"));
    resultsDock_->setWindowTitle(tr("Results"));
    auto* form = qobject_cast<QFormLayout*>(trialDock_->widget()->layout());
    const QString labels[] = {tr("Scene"),  tr("Task"),  tr("Trainee"),      QString(),
                              tr("Method"), tr("Input"), tr("Trainee seed"), tr("Speed")};
    for (int row = 0; row < 8; ++row) {
        if (auto* item = form->itemAt(row, QFormLayout::LabelRole)) {
            if (auto* label = qobject_cast<QLabel*>(item->widget())) label->setText(labels[row]);
        }
    }
    traineeBox_->lineEdit()->setPlaceholderText(tr("the trainee's name"));
    const QString methods[] = {tr("Ours: particles and assisted grasp"), tr("Physics only"),
                               tr("Gesture binding"), tr("Controller grab")};
    for (int i = 0; i < 4; ++i)
        methodBox_->setItemText(i, methods[i]);
    const QString inputs[] = {tr("Desktop hand (mouse and keys)"), tr("Hand script (reference)"),
                              tr("Recording…"), tr("Leap Motion"), tr("OpenXR (Vive)")};
    for (int i = 0; i < 5; ++i)
        inputBox_->setItemText(i, inputs[i]);
    const QString speeds[] = {tr("real time"), tr("2×"), tr("4×"), tr("8×"),
                              tr("as fast as possible")};
    for (int i = 0; i < 5; ++i)
        speedBox_->setItemText(i, speeds[i]);
    seedBox_->setToolTip(tr("A synthetic trainee: the script varied by this seed (— : none)"));
    startButton_->setText(tr("Start trial"));
    stopButton_->setText(tr("Stop"));
    replayButton_->setText(tr("Replay"));
    pauseButton_->setText(tr("Pause"));
    signInButton_->setText(trainer_ ? tr("Signed in: %1").arg(qs(trainer_->trainerName()))
                                    : tr("Trainer sign-in…"));
    exportButton_->setText(tr("Export…"));
    resultsTabs_->setTabText(0, tr("Trials"));
    resultsTabs_->setTabText(1, tr("Summary"));
    trialsTable_->setHorizontalHeaderLabels({tr("Trainee"), tr("Task"), tr("Method"), tr("#"),
                                             tr("Result"), tr("Time (s)"), tr("Started")});
    summaryTable_->setHorizontalHeaderLabels({tr("Task"), tr("Method"), tr("n"), tr("Success (%)"),
                                              tr("Time (s)"), tr("Frame rate (Hz)"),
                                              tr("Drops / trial")});
    fileMenu_->setTitle(tr("&File"));
    openAction_->setText(tr("&Open scene file…"));
    importAction_->setText(tr("&Import a part (STL, OBJ, PLY, PCD)…"));
    databaseAction_->setText(tr("&Records database…"));
    exportAction_->setText(tr("&Export records…"));
    quitAction_->setText(tr("&Quit"));
    sceneMenu_->setTitle(tr("&Scene"));
    trialMenu_->setTitle(tr("&Trial"));
    startAction_->setText(tr("&Start"));
    stopAction_->setText(tr("S&top"));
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
    keys_->setText(
        tr("Desktop hand: mouse or WASD/arrows move, wheel or PageUp/PageDown "
           "depth, Space grips, Shift pinches, Q/E R/F Z/C turn, G locks the grip, "
           "H switches hands, Backspace resets; Alt+drag turns the camera. (F1: help)"));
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
    QSettings().setValue("language", language_);
}

void MainWindow::restoreSettings(const LaunchOptions& options) {
    QSettings s;
    restoreGeometry(s.value("geometry").toByteArray());
    if (s.contains("windowState")) {
        restoreState(s.value("windowState").toByteArray());
    } else {
        tabifyDockWidget(taskDock_, resultsDock_);
        taskDock_->raise();
    }
    const auto select = [](QComboBox* box, const QVariant& value) {
        const int i = box->findData(value);
        if (i >= 0) box->setCurrentIndex(i);
    };
    select(methodBox_, s.value("method", "ours"));
    select(speedBox_, s.value("speed", 1.0));
    controller_->setMethod(methodFromName(methodBox_->currentData().toString().toStdString()));
    controller_->setSpeed(speedBox_->currentData().toDouble());
    traineeBox_->setEditText(s.value("trainee").toString());
    const QString overlays = s.value("overlays").toString();
    const view::Overlays o = [&] {
        try {
            return view::Overlays::parse(overlays.toStdString());
        } catch (const std::invalid_argument&) {
            return view::Overlays{};
        }
    }();
    const bool on[5] = {o.particles, o.bones, o.contacts, o.graspState, o.graspPair};
    for (int i = 0; i < 5; ++i)
        overlayActions_[i]->setChecked(on[i]);
    applyOverlays();
    camera_ = std::clamp(s.value("camera", 0).toInt(), 0, 2);

    const QString lang =
        options.language.isEmpty() ? s.value("language", "en").toString() : options.language;
    if (lang != "en") setLanguage(lang);

    QString input = options.input;
    if (input == "desktop" || input == "script" || input == "leap" || input == "openxr") {
        select(inputBox_, input);
    } else if (!input.isEmpty()) {
        select(inputBox_, "recording");
        inputBox_->setProperty("recording", input);
    }

    dbUrl_ = options.database.isEmpty() ? s.value("database").toString() : options.database;
    openRecords(dbUrl_.isEmpty() ? qs(records::defaultDatabaseUrl()) : dbUrl_);

    const QString scene =
        options.scene.isEmpty() ? s.value("scene", "workbench").toString() : options.scene;
    loadScene(scene, options.task.isEmpty() ? s.value("task").toString() : options.task);
}

void MainWindow::saveSettings() {
    QSettings s;
    s.setValue("geometry", saveGeometry());
    s.setValue("windowState", saveState());
    s.setValue("scene", sceneName());
    s.setValue("task", qs(controller_->task()));
    s.setValue("method", methodBox_->currentData());
    s.setValue("speed", speedBox_->currentData());
    s.setValue("trainee", traineeBox_->currentText());
    s.setValue("overlays", qs(view_->overlays().names()));
    s.setValue("camera", camera_);
    s.setValue("language", language_);
    if (!dbUrl_.isEmpty()) s.setValue("database", dbUrl_);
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

void MainWindow::openRecords(const QString& url) {
    try {
        records_ = records::Records::open(url.toStdString());
        traineeBox_->clear();
        if (records_->connected()) {
            for (const records::Trainee& t : records_->trainees())
                traineeBox_->addItem(qs(t.name));
        } else {
            showMessage(tr("The records server %1 cannot be reached: trials are kept on this "
                           "workstation and sent when it is back.")
                            .arg(qs(records_->url().redacted())),
                        "info");
        }
        traineeBox_->setEditText(QSettings().value("trainee").toString());
    } catch (const std::exception& e) {
        records_.reset();
        showMessage(
            tr("The records cannot be opened, so trials will not be saved: %1").arg(qs(e.what())),
            "error");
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
    if (loader_.isRunning()) {
        showMessage(tr("A scene is still loading."), "info");
        return false;
    }
    if (controller_->trialRunning()) controller_->abortTrial();
    loading_->show();
    statusBar()->showMessage(tr("Loading %1…").arg(what));
    const std::string taskId = task.toStdString();
    loader_.setFuture(QtConcurrent::run([make = std::move(make), taskId]() {
        auto out = std::make_shared<Loaded>();
        try {
            out->scene = make();
            if (out->scene.tasks.empty())
                throw std::invalid_argument(out->scene.file + ": the scene has no task to run");
            out->task =
                !taskId.empty() && out->scene.task(taskId) ? taskId : out->scene.tasks.front().id;
            // parts and imported meshes are built here, off the window's thread
            out->warm =
                std::make_unique<TrialRun>(out->scene, out->task, InteractionMethod::Ours, "");
        } catch (const std::exception& e) {
            out->error = QString::fromStdString(e.what());
        }
        return out;
    }));
    return true;
}

void MainWindow::importPart() {
    if (controller_->scene().name.empty()) return;
    const QString file = QFileDialog::getOpenFileName(
        this, tr("Import a part"), QString(),
        tr("CAD meshes and scans (*.stl *.obj *.ply *.pcd);;All files (*)"));
    if (file.isEmpty()) return;
    bool ok = false;
    const QStringList units = {tr("millimetres"), tr("metres"), tr("inches")};
    const QString unit = QInputDialog::getItem(this, tr("Import a part"), tr("The file's unit:"),
                                               units, 0, false, &ok);
    if (!ok) return;
    importPartFile(file, unit == units[1] ? 1.0 : unit == units[2] ? 0.0254 : 0.001);
}

bool MainWindow::importPartFile(const QString& file, double unit) {
    SceneDescription scene = controller_->scene();
    const std::string path = QFileInfo(file).absoluteFilePath().toStdString();
    const QString stem = QFileInfo(file).completeBaseName();
    // holds the imported model until the background run has it (the model cache is weak)
    auto keep = std::make_shared<std::shared_ptr<const PartAsset>>();
    return startLoad(
        [scene, path, unit, stem, keep]() mutable {
            SceneObject part;
            int n = 1;
            while (scene.part("imported-" + std::to_string(n)))
                ++n;
            part.id = "imported-" + std::to_string(n);
            part.name = stem.toStdString();
            part.geometry.type = "mesh";
            part.geometry.meshFile = path;
            part.geometry.meshUnit = unit;
            part.density = 1200.0;  // a plastic print, until the user says otherwise
            part.colour = {0.85, 0.55, 0.2};
            // the mesh is read here (the slow part), then stands on the bench in front
            *keep = partAsset(part.geometry);
            const auto bounds = (*keep)->mesh.bounds();
            part.pose.position =
                Vec3(0.0, 0.5 * (bounds.max().y() - bounds.min().y()) + 0.002, 0.2);
            scene.parts.push_back(part);
            return scene;
        },
        qs(controller_->task()), file);
}

bool MainWindow::sceneLoading() const {
    return loader_.isRunning();
}

QString MainWindow::sceneName() const {
    return qs(controller_->scene().name);
}

void MainWindow::sceneLoaded() {
    loading_->hide();
    statusBar()->clearMessage();
    const std::shared_ptr<Loaded> loaded = loader_.result();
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
    const int i = sceneBox_->findData(qs(loaded->scene.name));
    if (i >= 0) {
        sceneBox_->setCurrentIndex(i);
    } else {
        sceneBox_->addItem(qs(loaded->scene.title), qs(loaded->scene.file));
        sceneBox_->setCurrentIndex(sceneBox_->count() - 1);
    }
    fillTasks();
    if (!inputApplied_) {
        onInputChosen();  // the first scene: the input chosen at start
        inputApplied_ = true;
    } else {
        // the controller may have fallen back to the desktop hand (no script for this task)
        const char* const kinds[] = {"desktop", "script", "recording", "", "leap", "openxr"};
        const int k = inputBox_->findData(kinds[static_cast<int>(controller_->input())]);
        if (k >= 0) inputBox_->setCurrentIndex(k);
    }
    setCamera(camera_);  // the view itself follows the new run when it renders
    viewDirty_ = true;
    statusBar()->showMessage(tr("%1 loaded").arg(qs(loaded->scene.title)), 4000);
}

void MainWindow::fillTasks() {
    taskBox_->clear();
    for (const Task& t : controller_->scene().tasks)
        taskBox_->addItem(qs(t.title), qs(t.id));
    taskBox_->setCurrentIndex(taskBox_->findData(qs(controller_->task())));
}

void MainWindow::chooseDatabase() {
    bool ok = false;
    const QString current = records_ ? qs(records_->url().redacted()) : dbUrl_;
    const QString url = QInputDialog::getText(
        this, tr("Records database"),
        tr("sqlite:PATH, or postgresql://USER:PASSWORD@HOST:PORT/DATABASE (empty: this "
           "workstation's file)"),
        QLineEdit::Normal, current.contains("***") ? QString() : current, &ok);
    if (!ok) return;
    dbUrl_ = url.trimmed();
    trainer_.reset();
    trainee_.reset();
    session_.reset();
    openRecords(dbUrl_.isEmpty() ? qs(records::defaultDatabaseUrl()) : dbUrl_);
    QSettings s;
    if (dbUrl_.isEmpty())
        s.remove("database");
    else
        s.setValue("database", dbUrl_);
    retranslate();
}

void MainWindow::openSceneFile() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Open a scene file"), QString(),
                                                      tr("HandsOn scenes (*.json)"));
    if (!file.isEmpty()) loadScene(file);
}

void MainWindow::onTaskChosen() {
    try {
        controller_->setTask(taskBox_->currentData().toString().toStdString());
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
    }
}

void MainWindow::onMethodChosen() {
    try {
        controller_->setMethod(methodFromName(methodBox_->currentData().toString().toStdString()));
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
    }
    onTraineeChosen();
}

void MainWindow::onInputChosen() {
    const QString kind = inputBox_->currentData().toString();
    const std::optional<unsigned> seed =
        seedBox_->value() > 0 ? std::optional<unsigned>(static_cast<unsigned>(seedBox_->value()))
                              : std::nullopt;
    try {
        if (kind == "desktop") {
            controller_->setInput(InputKind::Desktop);
            vtkWidget_->setFocus();
        } else if (kind == "script") {
            controller_->setInput(InputKind::Script, {}, seed);
        } else if (kind == "leap") {
            controller_->setInput(InputKind::Leap);
        } else if (kind == "openxr") {
            controller_->setInput(InputKind::OpenXr);
        } else {
            QString file = inputBox_->property("recording").toString();
            inputBox_->setProperty("recording", QVariant());
            if (file.isEmpty()) {
                file = QFileDialog::getOpenFileName(
                    this, tr("Play a recording"), QString(),
                    tr("Hand recordings (*.jsonl *.json.lz *.lz);;All files (*)"));
            }
            if (file.isEmpty()) {
                inputBox_->setCurrentIndex(inputBox_->findData("desktop"));
                controller_->setInput(InputKind::Desktop);
                return;
            }
            controller_->setInput(InputKind::Recording, file);
        }
    } catch (const std::exception& e) {
        showMessage(tr("This input cannot be used: %1").arg(qs(e.what())), "error");
        inputBox_->setCurrentIndex(inputBox_->findData("desktop"));
        try {
            controller_->setInput(InputKind::Desktop);
        } catch (const std::exception&) {
        }
    }
}

void MainWindow::onSpeedChosen() {
    controller_->setSpeed(speedBox_->currentData().toDouble());
}

void MainWindow::onTraineeChosen() {
    const QString name = traineeBox_->currentText().trimmed();
    if (!records_ || name.isEmpty()) {
        trialNumber_->clear();
        return;
    }
    try {
        if (!trainee_ || qs(trainee_->name) != name) {
            trainee_ = records_->ensureTrainee(name.toStdString());
            session_ = records_->startSession(trainee_->id, records::workstationName());
            if (traineeBox_->findText(name) < 0) traineeBox_->addItem(name);
        }
        const int n = records_->connected()
                          ? records_->nextTrialNumber(
                                trainee_->id, controller_->scene().name, controller_->task(),
                                std::string(methodName(controller_->method())))
                          : 0;
        trialNumber_->setText(n > 0 ? tr("next: trial %1 of this task with this method").arg(n)
                                    : QString());
        refreshResults();
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
    }
}

// --- trials --------------------------------------------------------------------------------

void MainWindow::startTrial() {
    if (sceneLoading()) return;
    if (records_ && traineeBox_->currentText().trimmed().isEmpty()) {
        showMessage(tr("Type or choose the trainee's name first."), "error");
        traineeBox_->setFocus();
        return;
    }
    onTraineeChosen();
    if (controller_->input() == InputKind::Replay) onInputChosen();
    try {
        controller_->startTrial();
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
        return;
    }
    trialDock_->setProperty("startedAt", qs(records::utcNow()));
    clearMessage();
    outcome_->clear();
    startButton_->setEnabled(false);
    stopButton_->setEnabled(true);
    methodBox_->setEnabled(false);
    inputBox_->setEnabled(false);
    sceneBox_->setEnabled(false);
    taskBox_->setEnabled(false);
    vtkWidget_->setFocus();
}

void MainWindow::stopTrial() {
    controller_->abortTrial();
    showMessage(tr("The trial was stopped; it is not saved."), "info");
    startButton_->setEnabled(true);
    stopButton_->setEnabled(false);
    methodBox_->setEnabled(true);
    inputBox_->setEnabled(true);
    sceneBox_->setEnabled(true);
    taskBox_->setEnabled(true);
}

void MainWindow::onTrialFinished(const TrialReport& report, const records::StoredInput& input) {
    startButton_->setEnabled(true);
    stopButton_->setEnabled(false);
    methodBox_->setEnabled(true);
    inputBox_->setEnabled(true);
    sceneBox_->setEnabled(true);
    taskBox_->setEnabled(true);
    QString text;
    if (report.success) {
        text = tr("Success: all %1 steps in %2 s.")
                   .arg(report.stepsTotal)
                   .arg(report.completionTime, 0, 'f', 1);
    } else if (report.outcome == TaskOutcome::Failed) {
        text = tr("Failed: the time limit ran out with %1 of %2 steps done.")
                   .arg(report.stepsCompleted)
                   .arg(report.stepsTotal);
    } else {
        text = tr("Not finished: the input ended with %1 of %2 steps done.")
                   .arg(report.stepsCompleted)
                   .arg(report.stepsTotal);
    }
    if (report.drops > 0) text += " " + tr("Drops: %1.").arg(report.drops);
    outcome_->setText(text);
    outcome_->setStyleSheet(report.success ? "color:#145c24;" : "color:#7a1712;");
    lastTrialId_.clear();
    if (!records_ || !trainee_) {
        showMessage(text + " " + tr("(Not saved: the records are not available.)"),
                    report.success ? "success" : "error");
        return;
    }
    records::TrialRecord record =
        records::recordFromReport(report, trainee_->id, session_->id, input);
    record.startedAt = trialDock_->property("startedAt").toString().toStdString();
    try {
        const records::SaveResult saved = records_->saveTrial(std::move(record));
        lastTrialId_ = saved.where == records::SaveResult::Where::Stored ? saved.trialId : "";
        if (saved.where == records::SaveResult::Where::Queued)
            text += " " + tr("Saved on this workstation; it is sent when the records server is "
                             "back.");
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
    if (lastTrialId_.empty()) {
        showMessage(tr("The answers cannot be saved while the trial waits to be sent."), "info");
        return;
    }
    try {
        records_->saveQuestionnaire(lastTrialId_, questionnaire_->answers());
        statusBar()->showMessage(tr("Thank you: the answers are saved."), 5000);
    } catch (const std::exception& e) {
        showMessage(tr("The answers could not be saved: %1").arg(qs(e.what())), "error");
    }
    refreshResults();
}

void MainWindow::refreshResults() {
    if (!trialsTable_) return;
    trialsTable_->setRowCount(0);
    summaryTable_->setRowCount(0);
    exportButton_->setEnabled(trainer_.has_value());
    exportAction_->setEnabled(trainer_.has_value());
    if (!records_ || !records_->connected()) return;
    std::vector<records::TrialRecord> trials;
    std::map<std::string, std::string> names;
    try {
        if (trainer_) {
            trials = records_->trials(*trainer_);
            for (const records::Trainee& t : records_->allTrainees(*trainer_))
                names[t.id] = t.name;
        } else if (trainee_) {
            trials = records_->trials(records_->asTrainee(trainee_->id));
            names[trainee_->id] = trainee_->name;
        }
    } catch (const std::exception& e) {
        showMessage(tr("The results cannot be read: %1").arg(qs(e.what())), "error");
        return;
    }
    trialsTable_->setRowCount(static_cast<int>(trials.size()));
    int row = 0;
    for (auto it = trials.rbegin(); it != trials.rend(); ++it, ++row) {
        const records::TrialRecord& t = *it;
        const QString result = t.success ? tr("success") : tr("failed");
        const QString cells[7] = {
            qs(names[t.traineeId]),
            qs(t.scene + "/" + t.task),
            qs(t.method),
            QString::number(t.trialNumber),
            result,
            t.completionTime ? QString::number(*t.completionTime, 'f', 1) : QString("—"),
            qs(t.startedAt).left(19).replace('T', ' ')};
        for (int c = 0; c < 7; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setData(Qt::UserRole, qs(t.id));
            trialsTable_->setItem(row, c, item);
        }
    }
    trialsTable_->resizeColumnsToContents();
    if (!trainer_) {
        chart_->setText(tr("Sign in as a trainer to see everyone's summary and charts."));
        return;
    }
    const std::vector<records::SummaryRow> rows = records::summarise(trials);
    summaryTable_->setRowCount(static_cast<int>(rows.size()));
    const auto ms = [](const records::Stat& s, double scale, int digits) {
        if (!s.mean) return QString("—");
        QString out = QString::number(*s.mean * scale, 'f', digits);
        if (s.sd) out += " ± " + QString::number(*s.sd * scale, 'f', digits);
        return out;
    };
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const records::SummaryRow& s = rows[static_cast<std::size_t>(r)];
        const QString cells[7] = {qs(s.scene + "/" + s.task),   qs(s.method),
                                  QString::number(s.n),         ms(s.success, 100.0, 0),
                                  ms(s.completionTime, 1.0, 1), ms(s.frameRate, 1.0, 0),
                                  ms(s.drops, 1.0, 2)};
        for (int c = 0; c < 7; ++c)
            summaryTable_->setItem(r, c, new QTableWidgetItem(cells[c]));
    }
    summaryTable_->resizeColumnsToContents();
    // the charts of the report, drawn into a folder of this window, again only when the trials
    // shown changed (drawing them takes a while)
    const std::string chartsKey =
        std::to_string(trials.size()) + "/" + (trials.empty() ? "" : trials.back().id) + "/" +
        std::to_string(rows.empty() ? 0 : rows.front().questionnaire[0].n);
    if (chartsKey == chartsKey_) return;
    chartsKey_ = chartsKey;
    QTemporaryDir& charts = chartsDir_;
    try {
        report::ReportInfo info;
        info.command = "HandsOn results view";
        info.database = records_->url().redacted();
        info.version = records::appVersion();
        const report::ReportResult r =
            report::writeReport(charts.path().toStdString(), trials, info);
        QPixmap a(charts.filePath("charts/completion_time.png"));
        QPixmap b(charts.filePath("charts/success_rate.png"));
        if (!a.isNull() && !b.isNull()) {
            QPixmap both(a.width(), a.height() + b.height());
            both.fill(Qt::white);
            QPainter p(&both);
            p.drawPixmap(0, 0, a);
            p.drawPixmap(0, a.height(), b);
            p.end();
            chart_->setPixmap(both.scaledToWidth(560, Qt::SmoothTransformation));
        } else {
            chart_->setText(qs(r.chartsNote));
        }
    } catch (const std::exception& e) {
        chart_->setText(qs(e.what()));
    }
}

QuestionnaireDialog* MainWindow::questionnaire() const {
    return questionnaire_.data();
}

int MainWindow::resultRows() const {
    return trialsTable_->rowCount();
}

void MainWindow::signInTrainer() {
    if (!records_) return;
    TrainerDialog dialog(this);
    if (dialog.exec() != QDialog::Accepted) return;
    try {
        if (!records_->hasTrainers()) {
            records_->addTrainer(dialog.name().toStdString(), dialog.password().toStdString());
            showMessage(
                tr("Trainer account %1 created: the first of these records.").arg(dialog.name()),
                "success");
        }
        trainer_ =
            records_->asTrainer(dialog.name().toStdString(), dialog.password().toStdString());
    } catch (const std::exception& e) {
        showMessage(qs(e.what()), "error");
        return;
    }
    retranslate();
    resultsTabs_->setCurrentIndex(1);
}

void MainWindow::exportRecords() {
    if (!records_ || !trainer_) {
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
    if (!records_ || !trainer_) {
        showMessage(tr("Only a signed-in trainer may export."), "error");
        return false;
    }
    try {
        const records::ExportResult r = records::exportRecords(
            *records_, *trainer_, dir.toStdString(), records::ExportFormat::Csv, pseudonymise);
        showMessage(tr("Exported %1 trials into %2.").arg(r.trials).arg(dir), "success");
        return true;
    } catch (const std::exception& e) {
        showMessage(tr("The export failed: %1").arg(qs(e.what())), "error");
        return false;
    }
}

void MainWindow::replaySelected() {
    const auto selected = trialsTable_->selectedItems();
    if (selected.isEmpty() || !records_) {
        showMessage(tr("Choose a trial in the list to replay it."), "info");
        return;
    }
    const std::string id = selected.front()->data(Qt::UserRole).toString().toStdString();
    try {
        const records::Viewer viewer =
            trainer_ ? *trainer_ : records_->asTrainee(trainee_ ? trainee_->id : "");
        const auto trial = records_->trial(viewer, id);
        if (!trial) throw std::runtime_error("the trial is gone");
        if (trial->scene != controller_->scene().name) {
            controller_->setScene(findScene(trial->scene), trial->task);
            fillTasks();
        } else if (trial->task != controller_->task()) {
            controller_->setTask(trial->task);
        }
        controller_->setMethod(methodFromName(trial->method));
        controller_->setInput(InputKind::Replay, {}, {}, &trial->input);
        seekSlider_->setRange(0, static_cast<int>(std::ceil(controller_->inputDuration() * 10.0)));
        pauseButton_->setChecked(false);
        controller_->startTrial();
        showMessage(tr("Replaying trial %1 of %2 (%3).")
                        .arg(trial->trialNumber)
                        .arg(qs(trial->task), qs(trial->method)),
                    "info");
    } catch (const std::exception& e) {
        showMessage(tr("This trial cannot be replayed: %1").arg(qs(e.what())), "error");
    }
}

// --- the view ----------------------------------------------------------------------------

void MainWindow::setCamera(int preset) {
    camera_ = preset;
    if (!controller_->run()) return;
    view_->setCamera(static_cast<view::CameraPreset>(preset), controller_->run()->instance(),
                     &controller_->run()->runner());
    viewDirty_ = true;
}

void MainWindow::applyOverlays() {
    view::Overlays o;
    o.particles = overlayActions_[0]->isChecked();
    o.bones = overlayActions_[1]->isChecked();
    o.contacts = overlayActions_[2]->isChecked();
    o.graspState = overlayActions_[3]->isChecked();
    o.graspPair = overlayActions_[4]->isChecked();
    view_->setOverlays(o);
    viewDirty_ = true;
}

void MainWindow::renderFrame() {
    if (!renderClock_.isValid()) renderClock_.start();
    const TrialRun* run = controller_->run();
    if (!run || sceneLoading()) return;
    if (controller_->runGeneration() != shownGeneration_) {
        // a fresh run (a new trial, scene, task or method): the same parts, new bodies
        view_->setScene(run->instance(), controller_->scene().task(controller_->task()));
        if (camera_ != 0) setCamera(camera_);
        shownGeneration_ = controller_->runGeneration();
        viewDirty_ = true;
    }
    if (controller_->input() == InputKind::Replay && !seekSlider_->isSliderDown())
        seekSlider_->setValue(static_cast<int>(controller_->playhead() * 10.0));
    if (!viewDirty_) return;
    viewDirty_ = false;
    view_->update(run->instance(), &run->runner());
    vtkWidget_->renderWindow()->Render();
    ++renderedFrames_;
    if (renderClock_.elapsed() >= 1000) {
        renderRate_ = static_cast<double>(renderedFrames_) * 1000.0 /
                      static_cast<double>(renderClock_.elapsed());
        renderedFrames_ = 0;
        renderClock_.restart();
    }
}

void MainWindow::refreshTaskPanel() {
    const TrialRun* run = controller_->run();
    if (!run) return;
    const TaskRunner& runner = run->runner();
    const Task& task = runner.task();
    const int current = runner.currentStep();
    instruction_->setText(current >= 0
                              ? qs(task.steps[static_cast<std::size_t>(current)].instruction)
                              : tr("All steps done."));
    if (steps_->count() != static_cast<int>(task.steps.size())) {
        steps_->clear();
        for (const TaskStep& s : task.steps)
            steps_->addItem(qs(s.instruction));
    }
    for (std::size_t i = 0; i < task.steps.size(); ++i) {
        const StepProgress& p = runner.progress()[i];
        QListWidgetItem* item = steps_->item(static_cast<int>(i));
        const QString mark = p.done ? "✔ " : (static_cast<int>(i) == current ? "▶ " : "· ");
        item->setText(mark + qs(task.steps[i].instruction) +
                      (p.done ? tr("  (%1 s)").arg(p.doneAt, 0, 'f', 1) : QString()));
        item->setForeground(
            p.done ? QColor("#1d7a33")
                   : (static_cast<int>(i) == current ? QColor("#1a4fa0") : QColor("#666666")));
    }
    if (controller_->trialRunning() && controller_->input() != InputKind::Replay) {
        timer_->setText(
            tr("%1 s of %2 s").arg(runner.elapsed(), 0, 'f', 1).arg(task.timeLimit, 0, 'f', 0));
    } else if (controller_->input() == InputKind::Replay) {
        timer_->setText(tr("replay %1 s of %2 s")
                            .arg(controller_->playhead(), 0, 'f', 1)
                            .arg(controller_->inputDuration(), 0, 'f', 1));
    } else {
        timer_->setText(tr("time limit %1 s").arg(task.timeLimit, 0, 'f', 0));
    }
}

void MainWindow::refreshLive() {
    const TrialRun* run = controller_->run();
    if (!run) return;
    const Simulation& sim = run->instance().simulation();
    QString held;
    for (const ScenePart& p : run->instance().parts()) {
        const GraspState s = sim.status(p.simId).state;
        if (s == GraspState::Grasped || s == GraspState::Bound)
            held += (held.isEmpty() ? "" : ", ") + qs(p.name) + " (" +
                    qs(std::string(graspStateName(s))) + ")";
    }
    live_->setText(tr("view %1 fps · simulation %2 frames/s · %3 ms a frame · %4 contacts · "
                      "held: %5")
                       .arg(renderRate_, 0, 'f', 0)
                       .arg(controller_->simulationRate(), 0, 'f', 0)
                       .arg(controller_->lastStepMs(), 0, 'f', 2)
                       .arg(sim.contacts().size())
                       .arg(held.isEmpty() ? tr("nothing") : held));
    QString device;
    if (const auto status = controller_->trackerStatus()) {
        device = tr("%1: %2, %3 Hz, confidence %4")
                     .arg(controller_->inputDescription(),
                          qs(std::string(trackerStateName(status->state))))
                     .arg(status->frameRate, 0, 'f', 0)
                     .arg(status->confidence, 0, 'f', 2);
        if (!status->device.empty()) device += " · " + qs(status->device);
        if (!status->detail.empty()) device += " · " + qs(status->detail);
    } else {
        device = tr("%1: %2 s of %3 s")
                     .arg(controller_->inputDescription())
                     .arg(controller_->playhead(), 0, 'f', 1)
                     .arg(controller_->inputDuration(), 0, 'f', 1);
    }
    const QString usb = device_->property("usb").toString();
    device_->setText(usb.isEmpty() ? device : device + "\n" + usb);
    keys_->setVisible(controller_->input() == InputKind::Desktop);
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
    DesktopHandTracker* hand = controller_->desktopHand();
    if (watched != vtkWidget_ || !hand) return QMainWindow::eventFilter(watched, event);
    QPoint& last = lastMouse_;
    switch (event->type()) {
        case QEvent::KeyPress:
        case QEvent::KeyRelease: {
            auto* e = static_cast<QKeyEvent*>(event);
            if (e->modifiers() & (Qt::ControlModifier | Qt::AltModifier)) break;
            const auto key = desktopKey(e->key());
            if (!key) break;
            if (!e->isAutoRepeat()) hand->setKey(*key, event->type() == QEvent::KeyPress);
            return true;
        }
        case QEvent::MouseMove: {
            auto* e = static_cast<QMouseEvent*>(event);
            const QPoint d = e->pos() - last;
            last = e->pos();
            if ((e->modifiers() & Qt::AltModifier) || (e->buttons() & Qt::MiddleButton)) break;
            hand->mouseMove(d.x(), -d.y());
            return true;
        }
        case QEvent::MouseButtonPress:
        case QEvent::MouseButtonRelease: {
            auto* e = static_cast<QMouseEvent*>(event);
            last = e->pos();
            if ((e->modifiers() & Qt::AltModifier) || e->button() == Qt::MiddleButton) break;
            const bool down = event->type() == QEvent::MouseButtonPress;
            if (e->button() == Qt::LeftButton) hand->setKey(DesktopKey::Grip, down);
            if (e->button() == Qt::RightButton) hand->setKey(DesktopKey::Pinch, down);
            vtkWidget_->setFocus();
            return true;
        }
        case QEvent::Wheel: {
            auto* e = static_cast<QWheelEvent*>(event);
            if (e->modifiers() & Qt::AltModifier) break;
            hand->wheel(e->angleDelta().y() / 120.0);
            return true;
        }
        default:
            break;
    }
    return QMainWindow::eventFilter(watched, event);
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
