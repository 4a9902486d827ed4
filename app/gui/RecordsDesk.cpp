#include "RecordsDesk.h"

#include <handson/records/Database.h>
#include <handson/records/Export.h>
#include <handson/xapi/Lrs.h>

#include <QFileDialog>
#include <QInputDialog>
#include <QLineEdit>
#include <QMessageBox>
#include <QtConcurrent/QtConcurrentRun>

#include "AppSettings.h"
#include "Dialogs.h"
#include "LearningRecords.h"
#include "LivePanel.h"
#include "MainMenus.h"
#include "RecordsSession.h"
#include "ResultsPanel.h"
#include "TrialController.h"
#include "TrialPanel.h"

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

struct RecordsDesk::Saver {
    std::string url;
    std::unique_ptr<records::Records> records;  ///< opened and used on the saving thread only

    /// The connection to `to`, opened (again) when it is another one. Throws as Records::open.
    records::Records& at(const std::string& to) {
        if (!records || url != to) {
            records.reset();
            records = records::Records::open(to);
            url = to;
        }
        return *records;
    }
};

RecordsDesk::RecordsDesk(DeskParts parts, QObject* parent)
    : QObject(parent),
      p_(std::move(parts)),
      session_(std::make_unique<RecordsSession>()),
      saver_("records-saver"),
      saverState_(std::make_shared<Saver>()) {
    xapi_ = new LearningRecords(this);
    connect(xapi_, &LearningRecords::statusChanged, this,
            [this](const QString& text) { p_.livePanel->setXapiStatus(text); });
    p_.livePanel->setXapiStatus(xapi_->statusText());
}

RecordsDesk::~RecordsDesk() {
    if (export_) export_->waitForFinished();  // the export's own connection ends with it
    // a save in flight is finished, not dropped; the connection closes on its own thread
    saver_.close([state = saverState_] { state->records.reset(); });
}

std::string RecordsDesk::databaseUrl() const {
    return url_.isEmpty() ? records::defaultDatabaseUrl() : url_.toStdString();
}

records::Records* RecordsDesk::records() {
    return session_->records();
}

void RecordsDesk::open(const QString& url, const AppSettings& settings) {
    url_ = url;
    try {
        session_->open(url.toStdString());
        p_.trialPanel->setTrainees({});
        if (session_->connected()) {
            std::vector<QString> names;
            for (const records::Trainee& t : session_->records()->trainees())
                names.push_back(qs(t.name));
            p_.trialPanel->setTrainees(names);
        } else {
            p_.message(tr("The records server %1 cannot be reached: trials are kept on this "
                          "workstation and sent when it is back.")
                           .arg(qs(session_->records()->url().redacted())),
                       "info");
        }
        p_.trialPanel->setTraineeText(AppSettings::savedTrainee());
    } catch (const std::exception& e) {
        p_.message(
            tr("The records cannot be opened, so trials will not be saved: %1").arg(qs(e.what())),
            "error");
    }
    if (!settings.secretsNote.isEmpty()) p_.message(settings.secretsNote, "info");
    openXapi(settings);
}

void RecordsDesk::chooseDatabase() {
    bool ok = false;
    records::Records* r = session_->records();
    const QString current = r ? qs(r->url().redacted()) : url_;
    const QString url = QInputDialog::getText(
        p_.window, tr("Records database"),
        tr("sqlite:PATH, or postgresql://USER:PASSWORD@HOST:PORT/DATABASE (empty: this "
           "workstation's file; the password is kept in the system keyring)"),
        QLineEdit::Normal, current.contains("***") ? QString() : current, &ok);
    if (!ok) return;
    open(url.trimmed(), AppSettings::load());
    const QString note = AppSettings::saveDatabase(url_);
    if (!note.isEmpty()) p_.message(note, "info");
    p_.resultsPanel->retranslate(session_->trainerName());  // signed out of the old records
    refreshResults();
}

// --- learning records (xAPI) ------------------------------------------------------------------

void RecordsDesk::openXapi(const AppSettings& s) {
    xapi::LrsConfig base;
    base.endpoint = s.lrsUrl.toStdString();
    base.key = s.lrsKey.toStdString();
    base.secret = s.lrsSecret.toStdString();
    base.caFile = s.lrsCaFile.toStdString();
    base.actor.kind =
        s.lrsActor == "mbox" ? xapi::ActorOptions::Kind::Mbox : xapi::ActorOptions::Kind::Account;
    base.actor.pseudonymise = s.lrsPseudonymise;
    base.timeoutS = 5.0;
    const xapi::LrsConfig config = xapi::lrsConfigFromEnvironment(base);
    xapi_->open(config,
                config.endpoint.empty() ? std::string() : xapi::defaultQueuePath(databaseUrl()));
}

QString RecordsDesk::xapiStatusText() const {
    return xapi_->statusText();
}

bool RecordsDesk::xapiBusy() const {
    return xapi_->busy();
}

void RecordsDesk::setLrs(const QString& url, const QString& key, const QString& secret) {
    AppSettings s = AppSettings::load();
    s.lrsUrl = url.trimmed();
    s.lrsKey = key;
    s.lrsSecret = secret;
    const QString note = s.saveLrs();
    if (!note.isEmpty()) p_.message(note, "info");
    openXapi(s);
}

void RecordsDesk::chooseLrs() {
    const std::optional<AppSettings> changed = gui::chooseLrs(p_.window, AppSettings::load());
    if (!changed) return;
    const QString note = changed->saveLrs();
    if (!note.isEmpty()) p_.message(note, "info");
    openXapi(*changed);
}

// --- trainees, trainers, exports --------------------------------------------------------------

void RecordsDesk::onTraineeChosen() {
    const QString name = p_.trialPanel->trainee();
    if (!session_->records() || name.isEmpty()) {
        p_.trialPanel->setTrialNumber({});
        return;
    }
    try {
        if (session_->chooseTrainee(name.toStdString())) p_.trialPanel->addTrainee(name);
        const TrialController& c = *p_.controller;
        const int n = session_->nextTrialNumber(c.scene().name, c.task(), c.method());
        p_.trialPanel->setTrialNumber(
            n > 0 ? tr("next: trial %1 of this task with this method").arg(n) : QString());
        refreshResults();
    } catch (const std::exception& e) {
        p_.message(qs(e.what()), "error");
    }
}

void RecordsDesk::refreshResults() {
    p_.menus->setExportEnabled(session_->trainer().has_value());
    p_.resultsPanel->refresh(session_->records(), session_->trainer(), session_->trainee());
}

void RecordsDesk::signInTrainer() {
    if (!session_->records()) return;
    TrainerDialog dialog(p_.window);
    if (dialog.exec() != QDialog::Accepted) return;
    try {
        if (session_->signIn(dialog.name().toStdString(), dialog.password().toStdString())) {
            p_.message(
                tr("Trainer account %1 created: the first of these records.").arg(dialog.name()),
                "success");
        }
    } catch (const std::exception& e) {
        p_.message(qs(e.what()), "error");
        return;
    }
    p_.resultsPanel->retranslate(session_->trainerName());
    refreshResults();
    p_.resultsPanel->showSummary();
}

void RecordsDesk::exportRecords() {
    if (!session_->records() || !session_->trainer()) {
        p_.message(tr("Only a signed-in trainer may export."), "error");
        return;
    }
    const QString dir = QFileDialog::getExistingDirectory(p_.window, tr("Export the records into"));
    if (dir.isEmpty()) return;
    const auto pick = QMessageBox::question(
        p_.window, tr("Pseudonymise?"),
        tr("Replace trainee names by pseudonyms (for sharing outside the company)?"));
    exportTo(dir, pick == QMessageBox::Yes);
}

bool RecordsDesk::exporting() const {
    return exporting_;
}

bool RecordsDesk::exportTo(const QString& dir, bool pseudonymise) {
    if (!session_->records() || !session_->trainer()) {
        p_.message(tr("Only a signed-in trainer may export."), "error");
        return false;
    }
    if (exporting()) {
        p_.message(tr("An export is still being written."), "info");
        return false;
    }
    // on a thread of its own, through a connection of its own: the window goes on meanwhile
    const std::string url = databaseUrl();
    const records::Viewer trainer = *session_->trainer();
    const std::string out = dir.toStdString();
    delete export_;
    export_ = new QFutureWatcher<QString>(this);
    connect(export_, &QFutureWatcher<QString>::finished, this, [this, dir] {
        const QString error = export_->result();
        exporting_ = false;
        p_.livePanel->setExportStatus({});
        if (error.startsWith("ok:")) {
            p_.message(tr("Exported %1 trials into %2.").arg(error.mid(3), dir), "success");
            emit exported(true);
        } else {
            p_.message(tr("The export failed: %1").arg(error), "error");
            emit exported(false);
        }
    });
    exporting_ = true;
    p_.livePanel->setExportStatus(tr("Exporting the records into %1…").arg(dir));
    export_->setFuture(QtConcurrent::run([url, trainer, out, pseudonymise]() -> QString {
        try {
            const auto records = records::Records::open(url);
            const records::ExportResult r = records::exportRecords(
                *records, trainer, out, records::ExportFormat::Csv, pseudonymise);
            return "ok:" + QString::number(r.trials);
        } catch (const std::exception& e) {
            return qs(e.what());
        }
    }));
    return true;
}

// --- a finished trial -------------------------------------------------------------------------

void RecordsDesk::saveTrial(const TrialReport& report, const records::StoredInput& input,
                            const QString& startedAt,
                            std::function<void(const QString&, const QString&)> done) {
    records::TrialRecord record = session_->recordOf(report, input, startedAt.toStdString());
    ++saving_;
    p_.livePanel->setSaveStatus(tr("Saving trial %1 to the records…").arg(record.trialNumber));
    saver_.post([self = QPointer<RecordsDesk>(this), state = saverState_, url = databaseUrl(),
                 record = std::move(record), done = std::move(done)] {
        records::SaveResult saved;
        QString error;
        try {
            saved = state->at(url).saveTrial(record);
        } catch (const std::exception& e) {
            error = qs(e.what());
        }
        SerialThread::reply<RecordsDesk>(self, [record, saved, error, done](RecordsDesk& me) {
            me.finishSave(record, saved, error, done);
        });
    });
}

void RecordsDesk::finishSave(const records::TrialRecord& record, const records::SaveResult& saved,
                             const QString& error,
                             const std::function<void(const QString&, const QString&)>& done) {
    --saving_;
    if (saving_ == 0) p_.livePanel->setSaveStatus({});
    if (!error.isEmpty()) {
        done({}, error);
        return;
    }
    session_->noteSaved(record, saved);
    QString text;
    if (saved.where == records::SaveResult::Where::Queued)
        text = tr("Saved on this workstation; it is sent when the records server is back.");
    if (xapi_->configured() && session_->lastSaved() && session_->trainee()) {
        const records::TrialRecord& t = *session_->lastSaved();
        std::string pseudonym;
        if (xapi_->pseudonymise() && session_->connected())
            pseudonym = session_->records()->pseudonymOf(t.traineeId);
        xapi_->send(t, *session_->trainee(), pseudonym, p_.controller->scene());
    }
    refreshResults();
    onTraineeChosen();
    done(text, {});
}

void RecordsDesk::askQuestionnaire() {
    auto* dialog = new QuestionnaireDialog(p_.window);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    connect(dialog, &QDialog::finished, this, &RecordsDesk::onQuestionnaireDone);
    questionnaire_ = dialog;
    dialog->open();
}

void RecordsDesk::onQuestionnaireDone(int result) {
    if (result != QDialog::Accepted || !questionnaire_) return;
    if (!session_->canAnswer()) {
        p_.message(tr("The answers cannot be saved while the trial waits to be sent."), "info");
        return;
    }
    // on the records' saving thread, after the trial's own save (the window goes on)
    ++saving_;
    p_.livePanel->setSaveStatus(tr("Saving the answers to the records…"));
    saver_.post([self = QPointer<RecordsDesk>(this), state = saverState_, url = databaseUrl(),
                 id = session_->lastTrialId(), answers = questionnaire_->answers()] {
        QString error;
        try {
            state->at(url).saveQuestionnaire(id, answers);
        } catch (const std::exception& e) {
            error = qs(e.what());
        }
        SerialThread::reply<RecordsDesk>(self, [error](RecordsDesk& me) {
            --me.saving_;
            if (me.saving_ == 0) me.p_.livePanel->setSaveStatus({});
            if (error.isEmpty())
                me.p_.status(tr("Thank you: the answers are saved."));
            else
                me.p_.message(tr("The answers could not be saved: %1").arg(error), "error");
            me.refreshResults();
        });
    });
}

}  // namespace handson::gui
