#pragma once
// The results panel (right dock, tabbed with the task): the trials the signed-in trainer (or the
// current trainee) may see, with the replay row; and the trainer's summary per task and method
// with the report's charts, sign-in and export.

#include <handson/records/Export.h>
#include <handson/records/Records.h>

#include <QTemporaryDir>
#include <QWidget>

#include <optional>
#include <string>

class QLabel;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace handson::gui {

class ReplayPanel;
class TrialController;

class ResultsPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ResultsPanel(TrialController& controller, QWidget* parent = nullptr);
    /// `trainer`: the signed-in trainer's name, empty when none is.
    void retranslate(const QString& trainer);
    /// Reads the trials `trainer` (or else `trainee`) may see and shows them; with a trainer,
    /// the summary and charts too. Emits problem() when the records cannot be read.
    void refresh(records::Records* records, const std::optional<records::Viewer>& trainer,
                 const std::optional<records::Trainee>& trainee);
    int rows() const;
    /// The id of the trial chosen in the list; empty when none is.
    std::string selectedTrial() const;
    void showSummary();
    ReplayPanel& replay() { return *replay_; }

  signals:
    void signInClicked();
    void exportClicked();
    void problem(const QString& text);

  private:
    void showCharts(const std::vector<records::TrialRecord>& trials,
                    const std::vector<records::SummaryRow>& rows, const records::Records& records);

    QTabWidget* tabs_ = nullptr;
    QTableWidget* trialsTable_ = nullptr;
    QTableWidget* summaryTable_ = nullptr;
    QLabel* chart_ = nullptr;
    QPushButton* signInButton_ = nullptr;
    QPushButton* exportButton_ = nullptr;
    ReplayPanel* replay_ = nullptr;
    QTemporaryDir chartsDir_;  ///< the summary's charts
    std::string chartsKey_;    ///< the trials they were drawn from
};

}  // namespace handson::gui
