#include "ResultsPanel.h"

#include "ReplayPanel.h"

#include <handson/records/Export.h>
#include <handson/records/TrialData.h>
#include <handson/report/Report.h>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QScrollArea>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

#include <map>

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

ResultsPanel::ResultsPanel(TrialController& controller, QWidget* parent) : QWidget(parent) {
    setObjectName("resultsPanel");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    tabs_ = new QTabWidget;
    tabs_->setObjectName("resultsTabs");
    layout->addWidget(tabs_);
    auto* trialsPage = new QWidget;
    auto* trialsLayout = new QVBoxLayout(trialsPage);
    trialsTable_ = new QTableWidget(0, 7);
    trialsTable_->setObjectName("trialsTable");
    trialsTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
    trialsTable_->setSelectionMode(QAbstractItemView::SingleSelection);
    trialsTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    trialsTable_->horizontalHeader()->setStretchLastSection(true);
    trialsTable_->verticalHeader()->hide();
    trialsLayout->addWidget(trialsTable_, 1);
    replay_ = new ReplayPanel(controller);
    trialsLayout->addWidget(replay_);
    tabs_->addTab(trialsPage, "");
    auto* summaryPage = new QWidget;
    auto* summaryLayout = new QVBoxLayout(summaryPage);
    auto* trainerRow = new QHBoxLayout;
    signInButton_ = new QPushButton;
    signInButton_->setObjectName("signInButton");
    connect(signInButton_, &QPushButton::clicked, this, &ResultsPanel::signInClicked);
    exportButton_ = new QPushButton;
    exportButton_->setObjectName("exportButton");
    connect(exportButton_, &QPushButton::clicked, this, &ResultsPanel::exportClicked);
    trainerRow->addWidget(signInButton_);
    trainerRow->addWidget(exportButton_);
    trainerRow->addStretch(1);
    summaryLayout->addLayout(trainerRow);
    summaryTable_ = new QTableWidget(0, 7);
    summaryTable_->setObjectName("summaryTable");
    summaryTable_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    summaryTable_->verticalHeader()->hide();
    summaryLayout->addWidget(summaryTable_, 1);
    chart_ = new QLabel;
    chart_->setObjectName("chart");
    chart_->setAlignment(Qt::AlignCenter);
    auto* scroll = new QScrollArea;
    scroll->setWidget(chart_);
    scroll->setWidgetResizable(true);
    scroll->setMinimumHeight(160);
    summaryLayout->addWidget(scroll, 1);
    tabs_->addTab(summaryPage, "");
}

void ResultsPanel::retranslate(const QString& trainer) {
    replay_->retranslate();
    signInButton_->setText(trainer.isEmpty() ? tr("Trainer sign-in…")
                                             : tr("Signed in: %1").arg(trainer));
    exportButton_->setText(tr("Export…"));
    tabs_->setTabText(0, tr("Trials"));
    tabs_->setTabText(1, tr("Summary"));
    trialsTable_->setHorizontalHeaderLabels({tr("Trainee"), tr("Task"), tr("Method"), tr("#"),
                                             tr("Result"), tr("Time (s)"), tr("Started")});
    summaryTable_->setHorizontalHeaderLabels({tr("Task"), tr("Method"), tr("n"), tr("Success (%)"),
                                              tr("Time (s)"), tr("Frame rate (Hz)"),
                                              tr("Drops / trial")});
}

int ResultsPanel::rows() const {
    return trialsTable_->rowCount();
}

std::string ResultsPanel::selectedTrial() const {
    const auto selected = trialsTable_->selectedItems();
    if (selected.isEmpty()) return {};
    return selected.front()->data(Qt::UserRole).toString().toStdString();
}

void ResultsPanel::showSummary() {
    tabs_->setCurrentIndex(1);
}

void ResultsPanel::refresh(records::Records* records, const std::optional<records::Viewer>& trainer,
                           const std::optional<records::Trainee>& trainee) {
    trialsTable_->setRowCount(0);
    summaryTable_->setRowCount(0);
    exportButton_->setEnabled(trainer.has_value());
    if (!records || !records->connected()) return;
    std::vector<records::TrialRecord> trials;
    std::map<std::string, std::string> names;
    try {
        if (trainer) {
            trials = records->trials(*trainer);
            for (const records::Trainee& t : records->allTrainees(*trainer))
                names[t.id] = t.name;
        } else if (trainee) {
            trials = records->trials(records->asTrainee(trainee->id));
            names[trainee->id] = trainee->name;
        }
    } catch (const std::exception& e) {
        emit problem(tr("The results cannot be read: %1").arg(qs(e.what())));
        return;
    }
    trialsTable_->setRowCount(static_cast<int>(trials.size()));
    int row = 0;
    for (auto it = trials.rbegin(); it != trials.rend(); ++it, ++row) {
        const records::TrialRecord& t = *it;
        const QString result = t.success ? tr("success") : tr("failed");
        const QString cells[7] = {
            qs(names[t.traineeId]),
            qs(t.scene + "/" + t.task),
            qs(t.method),
            QString::number(t.trialNumber),
            result,
            t.completionTime ? QString::number(*t.completionTime, 'f', 1) : QString("—"),
            qs(t.startedAt).left(19).replace('T', ' ')};
        for (int c = 0; c < 7; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setData(Qt::UserRole, qs(t.id));
            trialsTable_->setItem(row, c, item);
        }
    }
    trialsTable_->resizeColumnsToContents();
    if (!trainer) {
        chart_->setText(tr("Sign in as a trainer to see everyone's summary and charts."));
        return;
    }
    const std::vector<records::SummaryRow> rows = records::summarise(trials);
    summaryTable_->setRowCount(static_cast<int>(rows.size()));
    const auto ms = [](const records::Stat& s, double scale, int digits) {
        if (!s.mean) return QString("—");
        QString out = QString::number(*s.mean * scale, 'f', digits);
        if (s.sd) out += " ± " + QString::number(*s.sd * scale, 'f', digits);
        return out;
    };
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const records::SummaryRow& s = rows[static_cast<std::size_t>(r)];
        const QString cells[7] = {qs(s.scene + "/" + s.task),   qs(s.method),
                                  QString::number(s.n),         ms(s.success, 100.0, 0),
                                  ms(s.completionTime, 1.0, 1), ms(s.frameRate, 1.0, 0),
                                  ms(s.drops, 1.0, 2)};
        for (int c = 0; c < 7; ++c)
            summaryTable_->setItem(r, c, new QTableWidgetItem(cells[c]));
    }
    summaryTable_->resizeColumnsToContents();
    showCharts(trials, rows, *records);
}

void ResultsPanel::showCharts(const std::vector<records::TrialRecord>& trials,
                              const std::vector<records::SummaryRow>& rows,
                              const records::Records& records) {
    // the charts of the report, drawn into a folder of this window, again only when the trials
    // shown changed (drawing them takes a while)
    const std::string chartsKey =
        std::to_string(trials.size()) + "/" + (trials.empty() ? "" : trials.back().id) + "/" +
        std::to_string(rows.empty() ? 0 : rows.front().questionnaire[0].n);
    if (chartsKey == chartsKey_) return;
    chartsKey_ = chartsKey;
    try {
        report::ReportInfo info;
        info.command = "HandsOn results view";
        info.database = records.url().redacted();
        info.version = records::appVersion();
        const report::ReportResult r =
            report::writeReport(chartsDir_.path().toStdString(), trials, info);
        QPixmap a(chartsDir_.filePath("charts/completion_time.png"));
        QPixmap b(chartsDir_.filePath("charts/success_rate.png"));
        if (!a.isNull() && !b.isNull()) {
            QPixmap both(a.width(), a.height() + b.height());
            both.fill(Qt::white);
            QPainter p(&both);
            p.drawPixmap(0, 0, a);
            p.drawPixmap(0, a.height(), b);
            p.end();
            chart_->setPixmap(both.scaledToWidth(560, Qt::SmoothTransformation));
        } else {
            chart_->setText(qs(r.chartsNote));
        }
    } catch (const std::exception& e) {
        chart_->setText(qs(e.what()));
    }
}

}  // namespace handson::gui
