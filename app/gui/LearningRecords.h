#pragma once
// The workstation's learning records (xAPI), sent off the GUI thread (issue 37). The queue and
// every request to the LRS live on a thread of their own: the window hands a saved trial over
// and goes on, and is told what the LRS did. An LRS that accepts and never answers costs the
// window nothing: its request ends at its timeout on that thread and the statements wait in the
// queue. Closing cancels a request in flight at once.

#include <handson/records/TrialData.h>
#include <handson/scenes/Scene.h>
#include <handson/xapi/Lrs.h>

#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "SerialThread.h"

namespace handson::gui {

class LearningRecords : public QObject {
    Q_OBJECT
  public:
    explicit LearningRecords(QObject* parent = nullptr);
    ~LearningRecords() override;

    /// The LRS the trials go to from now on (an empty endpoint: none), its queue at `queuePath`;
    /// what waited there since the last session is sent first.
    void open(const xapi::LrsConfig& config, const std::string& queuePath);
    /// Queues a saved trial's statements and sends what waits (nothing without an LRS).
    void send(const records::TrialRecord& trial, const records::Trainee& trainee,
              const std::string& pseudonym, const SceneDescription& scene);
    bool configured() const { return !config_.endpoint.empty(); }
    bool pseudonymise() const { return config_.actor.pseudonymise; }
    /// Whether a request to the LRS is on its way (the live panel says "sending").
    bool busy() const { return pending_ > 0; }
    /// What the live panel shows of the learning records now.
    QString statusText() const { return text_; }

  signals:
    void statusChanged(const QString& text);
    /// A job (open or send) is over; the status says what came of it.
    void finished();

  private:
    struct Outcome {
        bool open = false;  ///< the queue could be opened
        xapi::QueueStatus status;
        QString problem;
    };
    void post(std::function<Outcome()> job, int generation);
    void show(const Outcome& o);

    SerialThread thread_;
    std::shared_ptr<std::unique_ptr<xapi::XapiSink>> sink_;  ///< touched on thread_ only
    std::atomic<bool> cancel_{false};
    std::atomic<bool> closing_{false};
    xapi::LrsConfig config_;  ///< without secrets in anything shown
    int generation_ = 0;      ///< open() makes a new one: outcomes of an older one are not shown
    int pending_ = 0;
    QString text_;
};

}  // namespace handson::gui
