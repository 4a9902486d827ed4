#pragma once
// The trainer workstation's window: it wires the panels to the trial controller and the
// records. The scene view in the middle (Viewport), the trial (TrialPanel) on the left, the
// task's steps and timer (TaskPanel) and the results with replay (ResultsPanel, ReplayPanel) on
// the right, live figures and the device's state (LivePanel) below; the menus (MainMenus), the
// message bar, scene loading (SceneLoader), the records, the LRS and exports (RecordsDesk) and
// the settings (AppSettings). Every control has an object name the GUI tests find it by.

#include <handson/records/Records.h>
#include <handson/trial/TrialRun.h>

#include <QMainWindow>
#include <QTimer>
#include <QTranslator>

#include <functional>
#include <memory>

class QDockWidget;
class QLabel;
class QProgressBar;
class QPushButton;

namespace handson::view {
class SceneView;
}

namespace handson::gui {

class LivePanel;
class MainMenus;
class MessageBar;
class QuestionnaireDialog;
class RecordsDesk;
class ResultsPanel;
class SceneLoader;
class TaskPanel;
class TrialController;
class TrialPanel;
class Viewport;
struct LoadedScene;

struct LaunchOptions {
    QString scene = "workbench";
    QString task;
    /// desktop, script, leap, openxr, or a recording or hand script (.json) file
    QString input = "desktop";
    QString database;  ///< empty: the setting, else $HANDSON_DB, else the user's file
    QString language;  ///< empty: the setting, else English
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
    /// Opens a recorded grasp (a hand-object recording, devices HandObjectRecording.h): its scene
    /// (graspreplay sceneOf: the object on a bench the size of the recording's table) is built in
    /// the background, then the recording's hand is the input, ready to play with the chosen
    /// method. False and a message when it cannot be started; a file that cannot be read is a
    /// message naming it, and the scene stays.
    bool openRecordedGrasp(const QString& file);
    /// Trial > Put the parts back: every part where the scene has it (one on the floor too);
    /// a running trial is ended first (asked when the window is shown).
    void resetParts();
    QString sceneName() const;
    /// The message bar's text (errors, results), and its kind ("error", "success", "info").
    QString messageText() const;
    QString messageKind() const;
    TrialController& controller() { return *controller_; }
    records::Records* records();
    QuestionnaireDialog* questionnaire() const;
    /// Trials listed in the results panel.
    int resultRows() const;
    /// Rendered frames a second over the last second.
    double renderRate() const;
    view::SceneView& sceneView();
    void setLanguage(const QString& code);  ///< "en" or "zh_CN"
    /// Starts the signed-in trainer's export into `dir` (CSV) in the background (the message
    /// says when it is written). False, with a message, when it cannot start.
    bool exportTo(const QString& dir, bool pseudonymise);
    bool exporting() const;
    /// Learning records: the LRS the trials go to (empty: none), as the settings dialog sets it.
    void setLrs(const QString& url, const QString& key, const QString& secret);
    /// What the live panel says of the learning records' queue.
    QString xapiStatusText() const;
    /// Whether a request to the LRS is on its way (on the learning records' own thread).
    bool xapiBusy() const;

  protected:
    void closeEvent(QCloseEvent* event) override;
    void changeEvent(QEvent* event) override;

  private:
    void buildUi();
    void connectPanels();
    void retranslate();
    void restoreSettings(const LaunchOptions& options);
    void saveSettings();

    void showMessage(const QString& text, const QString& kind);
    void clearMessage();

    bool startLoad(std::function<SceneDescription()> make, const QString& task,
                   const QString& what);
    void sceneLoaded(const std::shared_ptr<LoadedScene>& loaded);
    void fillTasks();
    void onTaskChosen();
    void onMethodChosen();
    void onInputChosen();
    void startTrial();
    void stopTrial();
    void onTrialFinished(const TrialReport& report, const records::StoredInput& input);
    void replaySelected();
    void openSceneFile();
    void importPart();
    void chooseRecordedGrasp();
    void applyOverlays();

    std::unique_ptr<TrialController> controller_;
    RecordsDesk* desk_ = nullptr;
    MainMenus* menus_ = nullptr;
    QString startedAt_;  ///< when the running trial started (ISO 8601 UTC)

    Viewport* viewport_ = nullptr;
    SceneLoader* loader_ = nullptr;
    TrialPanel* trialPanel_ = nullptr;
    TaskPanel* taskPanel_ = nullptr;
    LivePanel* livePanel_ = nullptr;
    ResultsPanel* resultsPanel_ = nullptr;
    MessageBar* messageBar_ = nullptr;
    QProgressBar* loading_ = nullptr;
    QDockWidget* trialDock_ = nullptr;
    QDockWidget* taskDock_ = nullptr;
    QDockWidget* liveDock_ = nullptr;
    QDockWidget* resultsDock_ = nullptr;
    QString pendingRecording_;  ///< a recorded grasp whose scene loads: its input once it has

    QTimer liveTimer_;
    bool inputApplied_ = false;  ///< the input box's choice has reached the controller
    QTranslator translator_;
    QTranslator qtTranslator_;
    QString language_ = "en";
};

}  // namespace handson::gui
