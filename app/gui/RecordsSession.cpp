#include "RecordsSession.h"

#include <handson/records/Database.h>

#include <stdexcept>

namespace handson::gui {

void RecordsSession::open(const std::string& url) {
    trainer_.reset();
    trainee_.reset();
    session_.reset();
    lastTrialId_.clear();
    records_.reset();
    records_ = records::Records::open(url.empty() ? records::defaultDatabaseUrl() : url);
}

QString RecordsSession::trainerName() const {
    return trainer_ ? QString::fromStdString(trainer_->trainerName()) : QString();
}

bool RecordsSession::chooseTrainee(const std::string& name) {
    if (!records_) throw std::runtime_error("the records are not open");
    if (trainee_ && trainee_->name == name) return false;
    trainee_ = records_->ensureTrainee(name);
    session_ = records_->startSession(trainee_->id, records::workstationName());
    return true;
}

int RecordsSession::nextTrialNumber(const std::string& scene, const std::string& task,
                                    InteractionMethod method) {
    if (!connected() || !trainee_) return 0;
    return records_->nextTrialNumber(trainee_->id, scene, task, std::string(methodName(method)));
}

bool RecordsSession::signIn(const std::string& name, const std::string& password) {
    if (!records_) throw std::runtime_error("the records are not open");
    bool created = false;
    if (!records_->hasTrainers()) {
        records_->addTrainer(name, password);
        created = true;
    }
    trainer_ = records_->asTrainer(name, password);
    return created;
}

records::TrialRecord RecordsSession::recordOf(const TrialReport& report,
                                              const records::StoredInput& input,
                                              const std::string& startedAt) {
    if (!records_ || !trainee_) throw std::runtime_error("the records are not available");
    records::TrialRecord record =
        records::recordFromReport(report, trainee_->id, session_->id, input);
    record.startedAt = startedAt;
    record.endedAt = records::utcNow();
    return record;
}

void RecordsSession::noteSaved(records::TrialRecord record, const records::SaveResult& saved) {
    record.id = saved.trialId;
    lastSaved_ = std::move(record);
    lastTrialId_ = saved.where == records::SaveResult::Where::Stored ? saved.trialId : "";
}

std::optional<records::TrialRecord> RecordsSession::trial(const std::string& id) {
    if (!records_) return std::nullopt;
    const records::Viewer viewer =
        trainer_ ? *trainer_ : records_->asTrainee(trainee_ ? trainee_->id : "");
    return records_->trial(viewer, id);
}

}  // namespace handson::gui
