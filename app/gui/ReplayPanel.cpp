#include "ReplayPanel.h"

#include "TrialController.h"

#include <QHBoxLayout>
#include <QPushButton>
#include <QSlider>

#include <cmath>

namespace handson::gui {

ReplayPanel::ReplayPanel(TrialController& controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
    setObjectName("replayPanel");
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(0, 0, 0, 0);
    replayButton_ = new QPushButton;
    replayButton_->setObjectName("replayButton");
    connect(replayButton_, &QPushButton::clicked, this, &ReplayPanel::replayClicked);
    pauseButton_ = new QPushButton;
    pauseButton_->setObjectName("pauseButton");
    pauseButton_->setCheckable(true);
    connect(pauseButton_, &QPushButton::toggled, this,
            [this](bool on) { controller_.setPaused(on); });
    seekSlider_ = new QSlider(Qt::Horizontal);
    seekSlider_->setObjectName("seekSlider");
    seekSlider_->setRange(0, 0);
    connect(seekSlider_, &QSlider::sliderReleased, this,
            [this] { controller_.seek(seekSlider_->value() / 10.0); });
    row->addWidget(replayButton_);
    row->addWidget(pauseButton_);
    row->addWidget(seekSlider_, 1);
}

void ReplayPanel::retranslate() {
    replayButton_->setText(tr("Replay"));
    pauseButton_->setText(tr("Pause"));
}

void ReplayPanel::begin(double seconds) {
    seekSlider_->setRange(0, static_cast<int>(std::ceil(seconds * 10.0)));
    pauseButton_->setChecked(false);
}

void ReplayPanel::follow() {
    if (controller_.input() != InputKind::Replay || seekSlider_->isSliderDown()) return;
    seekSlider_->setValue(static_cast<int>(controller_.playhead() * 10.0));
}

}  // namespace handson::gui
