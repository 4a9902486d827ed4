#pragma once
// The workstation's hold on the records: the database it opened, the signed-in trainer, the
// trainee at the workstation and their session, and the trial last saved (for its
// questionnaire). The window asks; this talks to the records. Errors are exceptions with
// messages a user can read.

#include <handson/records/Records.h>
#include <handson/records/TrialData.h>
#include <handson/trial/TrialRun.h>

#include <QString>

#include <memory>
#include <optional>
#include <string>

namespace handson::gui {

class RecordsSession {
  public:
    /// Opens `url` (empty: this workstation's file); signs out and forgets the trainee. Throws,
    /// leaving no records open.
    void open(const std::string& url);
    records::Records* records() { return records_.get(); }
    bool connected() const { return records_ && records_->connected(); }
    const std::optional<records::Viewer>& trainer() const { return trainer_; }
    const std::optional<records::Trainee>& trainee() const { return trainee_; }
    QString trainerName() const;

    /// Trials go to the trainee `name` from now on (made when new, with a session). Returns
    /// whether it is a different trainee than before.
    bool chooseTrainee(const std::string& name);
    /// The number the next trial of this trainee, task and method gets; 0 when not known.
    int nextTrialNumber(const std::string& scene, const std::string& task,
                        InteractionMethod method);
    /// Signs `name` in (the first trainer of these records is created so). Returns whether the
    /// account was created.
    bool signIn(const std::string& name, const std::string& password);

    /// A finished trial of the chosen trainee as the records keep it (not yet saved: that is
    /// done off the window's thread, RecordsDesk). Throws when there is no trainee.
    records::TrialRecord recordOf(const TrialReport& report, const records::StoredInput& input,
                                  const std::string& startedAt);
    /// The trial was saved so (its id in `saved`): the last one, for its questionnaire.
    void noteSaved(records::TrialRecord record, const records::SaveResult& saved);
    /// The last trial saved, as it went to the records (its id filled in).
    const std::optional<records::TrialRecord>& lastSaved() const { return lastSaved_; }
    /// Whether the last trial saved can take its questionnaire (it is stored, not queued).
    bool canAnswer() const { return !lastTrialId_.empty(); }
    /// The stored trial the questionnaire answers (empty: none).
    const std::string& lastTrialId() const { return lastTrialId_; }
    /// A stored trial, as the trainer (or else the trainee) may see it.
    std::optional<records::TrialRecord> trial(const std::string& id);

  private:
    std::unique_ptr<records::Records> records_;
    std::optional<records::Viewer> trainer_;
    std::optional<records::Trainee> trainee_;
    std::optional<records::Session> session_;
    std::string lastTrialId_;
    std::optional<records::TrialRecord> lastSaved_;
};

}  // namespace handson::gui
