#pragma once
// The task panel (right dock): the current step's instruction, every step with its state and
// time, the timer, and the last trial's outcome.

#include <handson/trial/TrialRun.h>

#include <QWidget>

class QLabel;
class QListWidget;

namespace handson::gui {

class TrialController;

class TaskPanel : public QWidget {
    Q_OBJECT
  public:
    explicit TaskPanel(QWidget* parent = nullptr);
    /// Shows where the controller's run stands.
    void refresh(const TrialController& controller);
    void showOutcome(const QString& text, bool success);
    /// What a trainee reads of a finished trial: success and time, or how far it got; drops.
    static QString outcomeText(const TrialReport& report);
    /// Each threaded fastener that has been started, turned or has a tool on it: its state,
    /// torque, turns, the tool on it and its torque wrench's clicks (docs/fastening.md). Empty
    /// for a scene without threads or before anything was turned.
    static QString fasteningText(const SceneInstance& scene);
    void clearOutcome();

  private:
    QLabel* instruction_ = nullptr;
    QListWidget* steps_ = nullptr;
    QLabel* fastening_ = nullptr;
    QLabel* timer_ = nullptr;
    QLabel* outcome_ = nullptr;
};

}  // namespace handson::gui
