#pragma once
// The records side of the workstation's window: the records database (RecordsSession), the
// learning records sent to an LRS (LearningRecords, on a thread of its own), the trainer's
// sign-in and export (in the background), the trainee chosen, the trial saved and its
// questionnaire. The window wires its panels and menus to it; what goes wrong is a message.

#include <handson/records/Records.h>
#include <handson/trial/TrialRun.h>

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>

#include <functional>
#include <memory>
#include <string>

#include "SerialThread.h"

namespace handson::gui {

struct AppSettings;
class LearningRecords;
class LivePanel;
class MainMenus;
class QuestionnaireDialog;
class RecordsSession;
class ResultsPanel;
class TrialController;
class TrialPanel;

struct DeskParts {
    QWidget* window = nullptr;  ///< the parent of the dialogs
    TrialController* controller = nullptr;
    TrialPanel* trialPanel = nullptr;
    ResultsPanel* resultsPanel = nullptr;
    LivePanel* livePanel = nullptr;
    MainMenus* menus = nullptr;
    /// shows a message in the window's bar ("error", "success", "info")
    std::function<void(const QString& text, const QString& kind)> message;
    std::function<void(const QString& text)> status;  ///< a passing word in the status bar
};

class RecordsDesk : public QObject {
    Q_OBJECT
  public:
    explicit RecordsDesk(DeskParts parts, QObject* parent = nullptr);
    ~RecordsDesk() override;

    /// Opens the records at `url` (empty: this workstation's file) and the LRS of `settings`
    /// (read once by the caller: each read asks the keyring), saying what the keyring could
    /// not do.
    void open(const QString& url, const AppSettings& settings);
    const QString& url() const { return url_; }
    records::Records* records();
    RecordsSession& session() { return *session_; }

    /// File > Records database: asks for a URL and opens it.
    void chooseDatabase();
    /// File > Learning record store: the dialog, then the LRS it names.
    void chooseLrs();
    void setLrs(const QString& url, const QString& key, const QString& secret);
    QString xapiStatusText() const;
    bool xapiBusy() const;

    void onTraineeChosen();
    void refreshResults();
    void signInTrainer();
    /// File > Export: asks where and whether to pseudonymise.
    void exportRecords();
    /// Starts the signed-in trainer's export into `dir` (CSV) in the background: false, with a
    /// message, when it cannot start; the message says how it ended.
    bool exportTo(const QString& dir, bool pseudonymise);
    bool exporting() const;

    /// Saves a finished trial on the records' saving thread (its own connection to the
    /// records), then hands its statements to the LRS and calls `done` with what the message
    /// adds ("" when nothing) or why it could not be saved. Throws when there is no trainee.
    void saveTrial(const TrialReport& report, const records::StoredInput& input,
                   const QString& startedAt,
                   std::function<void(const QString& more, const QString& error)> done);
    /// Trials handed over and not yet saved.
    int saving() const { return saving_; }
    /// After a saved trial: the questionnaire, opened for the trainee.
    void askQuestionnaire();
    QuestionnaireDialog* questionnaire() const { return questionnaire_.data(); }

  signals:
    /// An export ended (its message is shown).
    void exported(bool ok);

  private:
    /// The records opened: url(), or this workstation's file.
    std::string databaseUrl() const;
    void openXapi(const AppSettings& settings);
    void finishSave(const records::TrialRecord& record, const records::SaveResult& saved,
                    const QString& error,
                    const std::function<void(const QString&, const QString&)>& done);
    void onQuestionnaireDone(int result);

    DeskParts p_;
    std::unique_ptr<RecordsSession> session_;
    LearningRecords* xapi_ = nullptr;
    QString url_;
    QPointer<QuestionnaireDialog> questionnaire_;
    QFutureWatcher<QString>* export_ = nullptr;
    bool exporting_ = false;
    // the saving thread: one connection of its own, opened there, for the url it was given
    SerialThread saver_;
    struct Saver;
    std::shared_ptr<Saver> saverState_;
    int saving_ = 0;
};

}  // namespace handson::gui
