#pragma once
// The trainer workstation's window: the scene view in the middle, the trial (scene, task,
// trainee, method, input) on the left, the task's steps and timer on the right, live figures and
// the device's state below, results and replay in their own panel. Every control has an object
// name the GUI tests find it by.

#include <handson/records/Records.h>
#include <handson/scenes/Trial.h>

#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QMainWindow>
#include <QPoint>
#include <QPointer>
#include <QTemporaryDir>
#include <QTimer>
#include <QTranslator>

#include <functional>
#include <memory>

class QAction;
class QComboBox;
class QDockWidget;
class QLabel;
class QListWidget;
class QPushButton;
class QSlider;
class QSpinBox;
class QTableWidget;
class QTabWidget;
class QVTKOpenGLNativeWidget;
class QProgressBar;

namespace handson::view {
class SceneView;
}

namespace handson::gui {

class TrialController;
class QuestionnaireDialog;

struct LaunchOptions {
    QString scene = "workbench";
    QString task;
    QString input = "desktop";  ///< desktop, script, leap, openxr, or a recording file
    QString database;           ///< empty: the setting, else $HANDSON_DB, else the user's file
    QString language;           ///< empty: the setting, else English
};

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    explicit MainWindow(const LaunchOptions& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    // --- what the GUI tests drive and read -------------------------------------------------
    /// Loads a built-in scene by name or a scene file, in the background. False (and a message
    /// in the window) when it cannot be read; the current scene stays.
    bool loadScene(const QString& nameOrFile, const QString& task = {});
    bool sceneLoading() const;
    /// Adds the user's own part (a mesh or scan, `unit` metres a file unit) to the scene, built
    /// in the background; it stands on the bench in front of the trainee. False and a message
    /// when it cannot be started.
    bool importPartFile(const QString& file, double unit);
    QString sceneName() const;
    /// The message bar's text (errors, results), and its kind ("error", "success", "info").
    QString messageText() const;
    QString messageKind() const;
    TrialController& controller() { return *controller_; }
    records::Records* records() { return records_.get(); }
    QuestionnaireDialog* questionnaire() const;
    /// Trials listed in the results panel.
    int resultRows() const;
    /// Rendered frames a second over the last second.
    double renderRate() const { return renderRate_; }
    view::SceneView& sceneView() { return *view_; }
    void setLanguage(const QString& code);  ///< "en" or "zh_CN"
    /// The signed-in trainer's export into `dir` (CSV). False, with a message, otherwise.
    bool exportTo(const QString& dir, bool pseudonymise);

  protected:
    void closeEvent(QCloseEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    void buildUi();
    void buildMenus();
    void retranslate();
    void restoreSettings(const LaunchOptions& options);
    void saveSettings();
    void openRecords(const QString& url);

    void showMessage(const QString& text, const QString& kind);
    void clearMessage();

    void sceneLoaded();
    void fillTasks();
    void onTaskChosen();
    void onMethodChosen();
    void onInputChosen();
    void onSpeedChosen();
    void onTraineeChosen();
    void startTrial();
    void stopTrial();
    void onTrialFinished(const TrialReport& report, const records::StoredInput& input);
    void onQuestionnaireDone(int result);
    void refreshResults();
    void refreshTaskPanel();
    void refreshLive();
    void renderFrame();
    void signInTrainer();
    void exportRecords();
    void replaySelected();
    void openSceneFile();
    void importPart();
    void chooseDatabase();
    bool startLoad(std::function<SceneDescription()> make, const QString& task,
                   const QString& what);
    void showHelp();
    void showAbout();
    void setCamera(int preset);
    void applyOverlays();

    std::unique_ptr<TrialController> controller_;
    std::unique_ptr<view::SceneView> view_;
    std::unique_ptr<records::Records> records_;
    std::optional<records::Viewer> trainer_;
    std::optional<records::Trainee> trainee_;
    std::optional<records::Session> session_;
    std::string lastTrialId_;
    QString pendingTask_;
    QString dbUrl_;

    QVTKOpenGLNativeWidget* vtkWidget_ = nullptr;
    QLabel* message_ = nullptr;
    QString messageKind_;
    QPushButton* messageClose_ = nullptr;
    QComboBox* sceneBox_ = nullptr;
    QComboBox* taskBox_ = nullptr;
    QComboBox* traineeBox_ = nullptr;
    QLabel* trialNumber_ = nullptr;
    QComboBox* methodBox_ = nullptr;
    QComboBox* inputBox_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QSpinBox* seedBox_ = nullptr;
    QPushButton* startButton_ = nullptr;
    QPushButton* stopButton_ = nullptr;
    QLabel* instruction_ = nullptr;
    QListWidget* steps_ = nullptr;
    QLabel* timer_ = nullptr;
    QLabel* outcome_ = nullptr;
    QLabel* live_ = nullptr;
    QLabel* device_ = nullptr;
    QLabel* keys_ = nullptr;
    QTabWidget* resultsTabs_ = nullptr;
    QTableWidget* trialsTable_ = nullptr;
    QTableWidget* summaryTable_ = nullptr;
    QLabel* chart_ = nullptr;
    QPushButton* signInButton_ = nullptr;
    QPushButton* exportButton_ = nullptr;
    QPushButton* replayButton_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QSlider* seekSlider_ = nullptr;
    QProgressBar* loading_ = nullptr;
    QDockWidget* trialDock_ = nullptr;
    QDockWidget* taskDock_ = nullptr;
    QDockWidget* liveDock_ = nullptr;
    QDockWidget* resultsDock_ = nullptr;
    QPointer<QuestionnaireDialog> questionnaire_;

    // menus and actions (retranslated)
    QMenu* fileMenu_ = nullptr;
    QMenu* sceneMenu_ = nullptr;
    QMenu* trialMenu_ = nullptr;
    QMenu* viewMenu_ = nullptr;
    QMenu* overlayMenu_ = nullptr;
    QMenu* languageMenu_ = nullptr;
    QMenu* helpMenu_ = nullptr;
    QAction* openAction_ = nullptr;
    QAction* importAction_ = nullptr;
    QAction* databaseAction_ = nullptr;
    QAction* exportAction_ = nullptr;
    QAction* quitAction_ = nullptr;
    QAction* startAction_ = nullptr;
    QAction* stopAction_ = nullptr;
    QAction* cameraActions_[3] = {};
    QAction* overlayActions_[5] = {};
    QAction* englishAction_ = nullptr;
    QAction* chineseAction_ = nullptr;
    QAction* helpAction_ = nullptr;
    QAction* aboutAction_ = nullptr;

    struct Loaded;
    QFutureWatcher<std::shared_ptr<Loaded>> loader_;
    QTimer renderTimer_;
    QTimer liveTimer_;
    long renderedFrames_ = 0;
    QTemporaryDir chartsDir_;    ///< the summary's charts
    std::string chartsKey_;      ///< the trials they were drawn from
    long shownGeneration_ = -1;  ///< the controller's run the view shows
    QElapsedTimer renderClock_;
    QPoint lastMouse_;
    double renderRate_ = 0.0;
    bool viewDirty_ = true;
    bool inputApplied_ = false;  ///< the input box's choice has reached the controller
    QTranslator translator_;
    QTranslator qtTranslator_;
    QString language_ = "en";
    int camera_ = 0;
};

}  // namespace handson::gui
