#include "MainMenus.h"

#include <handson/scenes/Resources.h>

#include <QAction>
#include <QDockWidget>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>

namespace handson::gui {

MainMenus::MainMenus(QMenuBar* bar, const std::vector<QDockWidget*>& docks, MenuHandlers handlers,
                     QObject* parent)
    : QObject(parent), h_(std::move(handlers)) {
    const auto add = [this](QMenu* menu, const char* role, const std::function<void()>& f,
                            const QKeySequence& keys = {}) {
        QAction* a = menu->addAction("");
        a->setObjectName(QString(role) + "Action");
        a->setShortcut(keys);
        connect(a, &QAction::triggered, this, [f] { f(); });
        actions_[role] = a;
    };
    file_ = bar->addMenu("");
    add(file_, "open", h_.openScene, QKeySequence::Open);
    add(file_, "import", h_.importPart, QKeySequence("Ctrl+I"));
    add(file_, "grasp", h_.openGrasp, QKeySequence("Ctrl+G"));
    add(file_, "database", h_.database);
    add(file_, "lrs", h_.lrs);
    add(file_, "export", h_.exportRecords, QKeySequence("Ctrl+E"));
    file_->addSeparator();
    add(file_, "quit", h_.quit, QKeySequence::Quit);

    scene_ = bar->addMenu("");
    for (const std::string& name : builtInScenes()) {
        const QString n = QString::fromStdString(name);
        scene_->addAction(n, this, [this, n] { h_.loadScene(n); });
    }

    trial_ = bar->addMenu("");
    add(trial_, "start", h_.start, QKeySequence("F5"));
    add(trial_, "stop", h_.stop, QKeySequence("Shift+F5"));
    add(trial_, "reset", h_.resetParts, QKeySequence("Ctrl+R"));

    view_ = bar->addMenu("");
    for (int i = 0; i < 3; ++i) {
        cameras_[i] = view_->addAction(
            "", this, [this, i] { h_.camera(i); }, QKeySequence(QString("Ctrl+%1").arg(i + 1)));
    }
    view_->addSeparator();
    overlay_ = view_->addMenu("");
    const char* shortcuts[5] = {"Ctrl+Shift+P", "Ctrl+Shift+B", "Ctrl+Shift+C", "Ctrl+Shift+G",
                                "Ctrl+Shift+O"};
    for (int i = 0; i < 5; ++i) {
        overlays_[i] = overlay_->addAction("");
        overlays_[i]->setCheckable(true);
        overlays_[i]->setShortcut(QKeySequence(shortcuts[i]));
        connect(overlays_[i], &QAction::toggled, this, [this] { h_.overlaysChanged(); });
    }
    view_->addSeparator();
    for (QDockWidget* d : docks)
        view_->addAction(d->toggleViewAction());

    language_ = bar->addMenu("");
    language_->addAction("English", this, [this] { h_.language("en"); });
    language_->addAction("简体中文", this, [this] { h_.language("zh_CN"); });

    help_ = bar->addMenu("");
    add(help_, "help", h_.help, QKeySequence::HelpContents);
    add(help_, "about", h_.about);
}

void MainMenus::retranslate() {
    file_->setTitle(tr("&File"));
    actions_["open"]->setText(tr("&Open scene file…"));
    actions_["import"]->setText(tr("&Import a part (STEP, IGES, STL, OBJ, PLY, PCD)…"));
    actions_["grasp"]->setText(tr("Open a recorded &grasp (hand and object)…"));
    actions_["database"]->setText(tr("&Records database…"));
    actions_["lrs"]->setText(tr("&Learning record store (xAPI)…"));
    actions_["export"]->setText(tr("&Export records…"));
    actions_["quit"]->setText(tr("&Quit"));
    scene_->setTitle(tr("&Scene"));
    trial_->setTitle(tr("&Trial"));
    actions_["start"]->setText(tr("&Start"));
    actions_["stop"]->setText(tr("S&top"));
    actions_["reset"]->setText(tr("&Put the parts back"));
    view_->setTitle(tr("&View"));
    cameras_[0]->setText(tr("Trainee's view"));
    cameras_[1]->setText(tr("Overview"));
    cameras_[2]->setText(tr("Close-up on the current step"));
    overlay_->setTitle(tr("Overlays"));
    const QString overlays[] = {tr("Skin particles"), tr("Bone capsules"),
                                tr("Contacts and normals"), tr("Grasp state of each part"),
                                tr("Opposing contact pair")};
    for (int i = 0; i < 5; ++i)
        overlays_[i]->setText(overlays[i]);
    language_->setTitle(tr("&Language"));
    help_->setTitle(tr("&Help"));
    actions_["help"]->setText(tr("Desktop hand and overlays"));
    actions_["about"]->setText(tr("&About HandsOn"));
}

view::Overlays MainMenus::overlays() const {
    view::Overlays o;
    o.particles = overlays_[0]->isChecked();
    o.bones = overlays_[1]->isChecked();
    o.contacts = overlays_[2]->isChecked();
    o.graspState = overlays_[3]->isChecked();
    o.graspPair = overlays_[4]->isChecked();
    return o;
}

void MainMenus::setOverlays(const view::Overlays& o) {
    const bool on[5] = {o.particles, o.bones, o.contacts, o.graspState, o.graspPair};
    for (int i = 0; i < 5; ++i)
        overlays_[i]->setChecked(on[i]);
}

void MainMenus::setExportEnabled(bool on) {
    actions_["export"]->setEnabled(on);
}

}  // namespace handson::gui
