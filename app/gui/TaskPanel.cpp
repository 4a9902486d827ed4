#include "TaskPanel.h"

#include "TrialController.h"

#include <handson/core/Simulation.h>
#include <handson/scenes/SceneInstance.h>

#include <QColor>
#include <QLabel>
#include <QListWidget>
#include <QStringList>
#include <QVBoxLayout>

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

TaskPanel::TaskPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("taskPanel");
    auto* layout = new QVBoxLayout(this);
    instruction_ = new QLabel;
    instruction_->setObjectName("instruction");
    instruction_->setWordWrap(true);
    QFont big = instruction_->font();
    big.setPointSizeF(big.pointSizeF() * 1.3);
    big.setBold(true);
    instruction_->setFont(big);
    steps_ = new QListWidget;
    steps_->setObjectName("steps");
    fastening_ = new QLabel;
    fastening_->setObjectName("fastening");
    fastening_->setWordWrap(true);
    fastening_->setTextFormat(Qt::RichText);
    timer_ = new QLabel;
    timer_->setObjectName("timer");
    timer_->setFont(big);
    outcome_ = new QLabel;
    outcome_->setObjectName("outcome");
    outcome_->setWordWrap(true);
    outcome_->setFont(big);
    layout->addWidget(instruction_);
    layout->addWidget(steps_, 1);
    layout->addWidget(fastening_);
    layout->addWidget(timer_);
    layout->addWidget(outcome_);
}

void TaskPanel::refresh(const TrialController& controller) {
    const TrialRun* run = controller.run();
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
    const QString fastening = fasteningText(run->instance());
    fastening_->setText(fastening);
    fastening_->setVisible(!fastening.isEmpty());
    if (controller.trialRunning() && controller.input() != InputKind::Replay) {
        timer_->setText(
            tr("%1 s of %2 s").arg(runner.elapsed(), 0, 'f', 1).arg(task.timeLimit, 0, 'f', 0));
    } else if (controller.input() == InputKind::Replay) {
        timer_->setText(tr("replay %1 s of %2 s")
                            .arg(controller.playhead(), 0, 'f', 1)
                            .arg(controller.inputDuration(), 0, 'f', 1));
    } else {
        timer_->setText(tr("time limit %1 s").arg(task.timeLimit, 0, 'f', 0));
    }
}

QString TaskPanel::fasteningText(const SceneInstance& scene) {
    const Simulation& sim = scene.simulation();
    const FasteningPass& f = sim.fastening();
    // what the trainee reads: the scene's name of the part
    const auto nameOf = [&](PartId id) {
        for (const ScenePart& p : scene.parts())
            if (p.simId == id) return qs(p.name);
        return qs(sim.physics().description(id).name);
    };
    // a torque wrench's click is shown for this long after it (s of the trial)
    constexpr double kClickShown = 2.0;
    QStringList lines;
    for (int j = 0; j < f.joints(); ++j) {
        const ThreadState& th = f.thread(j);
        int clicks = 0;
        double lastClick = -1.0, clickTorque = 0.0;
        bool turned = false, crossed = false;
        for (const FasteningEvent& e : f.events()) {
            if (e.joint != j) continue;
            turned = true;
            if (e.kind == FasteningEvent::Kind::Click) {
                ++clicks;
                lastClick = e.time;
                clickTorque = e.torque;
            }
            if (e.kind == FasteningEvent::Kind::CrossThreaded) crossed = true;
        }
        const int tool = f.jointTool(j);
        if (!turned && tool < 0 && th.phase == ThreadPhase::Free) continue;
        QString phase;
        switch (th.phase) {
            case ThreadPhase::Free:
                phase = tr("free");
                break;
            case ThreadPhase::Running:
                phase = tr("running in");
                break;
            case ThreadPhase::Seated:
                phase = tr("seated");
                break;
            case ThreadPhase::CrossThreaded:
                phase = tr("cross-threaded: jammed");
                break;
        }
        QString line = tr("<b>%1</b>: %2, %3 N·m (achieved %4 N·m), %5 turns")
                           .arg(nameOf(f.fastener(j)).toHtmlEscaped(), phase)
                           .arg(th.torque, 0, 'f', 1)
                           .arg(th.peakTorque, 0, 'f', 1)
                           .arg(th.turns(), 0, 'f', 2);
        if (tool >= 0)
            line += tr("; %1 on").arg(qs(std::string(toolKindName(f.toolSpec(tool).kind))));
        if (clicks > 0) {
            const bool fresh = sim.time() - lastClick <= kClickShown;
            line +=
                (fresh ? QString("; <span style=\"color:#1d7a33\"><b>%1</b></span>")
                       : QString("; %1"))
                    .arg(tr("CLICK at %1 N·m (%2 clicks)").arg(clickTorque, 0, 'f', 1).arg(clicks));
        }
        if (crossed) line = QString("<span style=\"color:#7a1712\">%1</span>").arg(line);
        lines << line;
    }
    return lines.join("<br>");
}

void TaskPanel::showOutcome(const QString& text, bool success) {
    outcome_->setText(text);
    outcome_->setStyleSheet(success ? "color:#145c24;" : "color:#7a1712;");
}

QString TaskPanel::outcomeText(const TrialReport& report) {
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
    return text;
}

void TaskPanel::clearOutcome() {
    outcome_->clear();
}

}  // namespace handson::gui
