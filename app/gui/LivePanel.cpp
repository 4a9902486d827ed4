#include "LivePanel.h"

#include "TrialController.h"

#include <handson/devices/UsbDiscovery.h>
#include <handson/scenes/SceneInstance.h>

#include <QFutureWatcher>
#include <QLabel>
#include <QStringList>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrent>

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

}  // namespace

LivePanel::LivePanel(QWidget* parent) : QWidget(parent) {
    setObjectName("livePanel");
    auto* layout = new QVBoxLayout(this);
    live_ = new QLabel;
    live_->setObjectName("live");
    device_ = new QLabel;
    device_->setObjectName("device");
    device_->setWordWrap(true);
    keys_ = new QLabel;
    keys_->setObjectName("keys");
    keys_->setWordWrap(true);
    xapi_ = new QLabel;
    xapi_->setObjectName("xapiStatus");
    xapi_->setWordWrap(true);
    layout->addWidget(live_);
    layout->addWidget(device_);
    layout->addWidget(xapi_);
    export_ = new QLabel;
    export_->setObjectName("exportStatus");
    export_->hide();
    layout->addWidget(export_);
    save_ = new QLabel;
    save_->setObjectName("saveStatus");
    save_->hide();
    layout->addWidget(save_);
    layout->addWidget(keys_);
    setMaximumHeight(140);
    layout->setSpacing(2);
}

void LivePanel::retranslate() {
    keys_->setText(
        tr("Desktop hand: mouse or WASD/arrows move, wheel or PageUp/PageDown "
           "depth, Space grips, Shift pinches, Q/E R/F Z/C turn, G locks the grip, "
           "H switches hands, Backspace resets; Alt+drag turns the camera. (F1: help)"));
}

void LivePanel::setXapiStatus(const QString& text) {
    xapi_->setText(text);
}

void LivePanel::setSaveStatus(const QString& text) {
    save_->setText(text);
    save_->setVisible(!text.isEmpty());
}

void LivePanel::setExportStatus(const QString& text) {
    export_->setText(text);
    export_->setVisible(!text.isEmpty());
}

void LivePanel::startUsbScan() {
    auto* usb = new QFutureWatcher<UsbScan>(this);
    connect(usb, &QFutureWatcher<UsbScan>::finished, this, [this, usb] {
        const UsbScan scan = usb->result();
        if (!scan.available) {
            usb_ = tr("USB: cannot be read (%1)").arg(qs(scan.unavailableReason));
        } else if (scan.trackers.empty()) {
            usb_ = tr("USB: no hand tracker attached (%1 devices)").arg(scan.devices.size());
        } else {
            QStringList names;
            for (const RecognisedTracker& t : scan.trackers)
                names << qs(t.name);
            usb_ =
                tr("USB: %1 (suggested input: %2)").arg(names.join(", "), qs(scan.suggestedSource));
        }
        usb->deleteLater();
    });
    usb->setFuture(QtConcurrent::run([] { return handson::scanUsb(); }));
}

void LivePanel::refresh(const TrialController& controller, double renderRate) {
    if (controller.seeking()) {
        live_->setText(tr("seeking in the replay…"));
        return;
    }
    const TrialRun* run = controller.run();
    if (!run) return;
    const Simulation& sim = run->instance().simulation();
    QString held, fallen;
    for (const ScenePart& p : run->instance().parts()) {
        const GraspState s = sim.status(p.simId).state;
        if (isHeld(s))
            held += (held.isEmpty() ? "" : ", ") + qs(p.name) + " (" +
                    qs(std::string(graspStateName(s))) + ")";
        if (sim.physics().onFloor(p.simId)) fallen += (fallen.isEmpty() ? "" : ", ") + qs(p.name);
    }
    live_->setText(tr("view %1 fps · simulation %2 frames/s · %3 ms a frame · %4 contacts · "
                      "held: %5")
                       .arg(renderRate, 0, 'f', 0)
                       .arg(controller.simulationRate(), 0, 'f', 0)
                       .arg(controller.lastStepMs(), 0, 'f', 2)
                       .arg(sim.contacts().size())
                       .arg(held.isEmpty() ? tr("nothing") : held) +
                   (fallen.isEmpty()
                        ? QString()
                        : tr(" · on the floor: %1 (Trial ▸ Put the parts back)").arg(fallen)));
    QString device;
    if (const auto status = controller.trackerStatus()) {
        device = tr("%1: %2, %3 Hz, confidence %4")
                     .arg(controller.inputDescription(),
                          qs(std::string(trackerStateName(status->state))))
                     .arg(status->frameRate, 0, 'f', 0)
                     .arg(status->confidence, 0, 'f', 2);
        if (!status->device.empty()) device += " · " + qs(status->device);
        if (!status->detail.empty()) device += " · " + qs(status->detail);
    } else {
        device = tr("%1: %2 s of %3 s")
                     .arg(controller.inputDescription())
                     .arg(controller.playhead(), 0, 'f', 1)
                     .arg(controller.inputDuration(), 0, 'f', 1);
    }
    device_->setText(usb_.isEmpty() ? device : device + "\n" + usb_);
    keys_->setVisible(controller.input() == InputKind::Desktop);
}

}  // namespace handson::gui
