#include "Dialogs.h"

#include <handson/devices/DesktopHand.h>
#include <handson/records/TrialData.h>
#include <handson/scenes/CadImport.h>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <vtkVersion.h>

#include <Eigen/Core>

namespace handson::gui {

QuestionnaireDialog::QuestionnaireDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("questionnaire");
    setWindowTitle(tr("How was this trial?"));
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(new QLabel(tr("Please rate this trial from 0 (not at all) to 10 (fully).")));
    auto* form = new QFormLayout;
    const QString items[4] = {tr("Comprehensibility: the task was easy to understand"),
                              tr("Complexity: the operation was simple to do"),
                              tr("Stability: held parts stayed in the hand"),
                              tr("Similarity to real operation")};
    for (int i = 0; i < 4; ++i) {
        auto* row = new QHBoxLayout;
        sliders_[i] = new QSlider(Qt::Horizontal);
        sliders_[i]->setObjectName(QString("item%1").arg(i));
        sliders_[i]->setRange(0, 10);
        sliders_[i]->setValue(5);
        sliders_[i]->setTickPosition(QSlider::TicksBelow);
        values_[i] = new QLabel("5");
        values_[i]->setMinimumWidth(24);
        connect(sliders_[i], &QSlider::valueChanged, values_[i],
                [label = values_[i]](int v) { label->setText(QString::number(v)); });
        row->addWidget(sliders_[i]);
        row->addWidget(values_[i]);
        form->addRow(items[i], row);
    }
    layout->addLayout(form);
    comment_ = new QPlainTextEdit;
    comment_->setObjectName("comment");
    comment_->setPlaceholderText(tr("Anything else? (optional)"));
    comment_->setMaximumHeight(90);
    layout->addWidget(comment_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Submit"));
    buttons->button(QDialogButtonBox::Cancel)->setText(tr("Skip"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

records::Questionnaire QuestionnaireDialog::answers() const {
    records::Questionnaire q;
    q.comprehensibility = sliders_[0]->value();
    q.complexity = sliders_[1]->value();
    q.stability = sliders_[2]->value();
    q.similarity = sliders_[3]->value();
    q.comment = comment_->toPlainText().toStdString();
    return q;
}

void QuestionnaireDialog::setAnswer(int item, int value) {
    if (item >= 0 && item < 4) sliders_[static_cast<std::size_t>(item)]->setValue(value);
}

void QuestionnaireDialog::setComment(const QString& text) {
    comment_->setPlainText(text);
}

TrainerDialog::TrainerDialog(QWidget* parent) : QDialog(parent) {
    setObjectName("trainerSignIn");
    setWindowTitle(tr("Trainer sign-in"));
    auto* form = new QFormLayout(this);
    name_ = new QLineEdit;
    name_->setObjectName("trainerName");
    password_ = new QLineEdit;
    password_->setObjectName("trainerPassword");
    password_->setEchoMode(QLineEdit::Password);
    form->addRow(tr("Trainer"), name_);
    form->addRow(tr("Password"), password_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
}

QString TrainerDialog::name() const {
    return name_->text().trimmed();
}
QString TrainerDialog::password() const {
    return password_->text();
}
void TrainerDialog::setName(const QString& name) {
    name_->setText(name);
}
void TrainerDialog::setPassword(const QString& password) {
    password_->setText(password);
}

namespace {

// the desktop hand's actions (devices/DesktopHand.cpp), for Qt Linguist
[[maybe_unused]] const char* const kDesktopActions[] = {
    QT_TRANSLATE_NOOP("DesktopHand", "move left"),
    QT_TRANSLATE_NOOP("DesktopHand", "move right"),
    QT_TRANSLATE_NOOP("DesktopHand", "move up"),
    QT_TRANSLATE_NOOP("DesktopHand", "move down"),
    QT_TRANSLATE_NOOP("DesktopHand", "move away from you"),
    QT_TRANSLATE_NOOP("DesktopHand", "move toward you"),
    QT_TRANSLATE_NOOP("DesktopHand", "turn left"),
    QT_TRANSLATE_NOOP("DesktopHand", "turn right"),
    QT_TRANSLATE_NOOP("DesktopHand", "tilt the fingers up"),
    QT_TRANSLATE_NOOP("DesktopHand", "tilt the fingers down"),
    QT_TRANSLATE_NOOP("DesktopHand", "roll the wrist left"),
    QT_TRANSLATE_NOOP("DesktopHand", "roll the wrist right"),
    QT_TRANSLATE_NOOP("DesktopHand", "close the hand (release: open)"),
    QT_TRANSLATE_NOOP("DesktopHand", "pinch thumb and index"),
    QT_TRANSLATE_NOOP("DesktopHand", "keep the hand closed / open it again"),
    QT_TRANSLATE_NOOP("DesktopHand", "switch between right and left hand"),
    QT_TRANSLATE_NOOP("DesktopHand", "back to the start pose"),
};

}  // namespace

QString helpHtml() {
    QString html = "<h2>" + QObject::tr("The desktop hand") + "</h2><p>" +
                   QObject::tr(
                       "Without a tracker, the mouse and keyboard drive the virtual hand. "
                       "Click into the view first. Hold Alt (or use the middle button) to "
                       "turn the camera with the mouse instead.") +
                   "</p><table border=1 cellpadding=4 cellspacing=0>";
    for (const DesktopBinding& b : desktopHandBindings()) {
        html += "<tr><td>" + QString::fromStdString(b.keys).toHtmlEscaped() + "</td><td>" +
                QCoreApplication::translate("DesktopHand", b.action.c_str()).toHtmlEscaped() +
                "</td></tr>";
    }
    html += "</table><h2>" + QObject::tr("Overlays") + "</h2><ul>";
    html += "<li><b>" + QObject::tr("Particles") + "</b>: " +
            QObject::tr("the physical particles on the skin that touch, push and rub parts") +
            "</li>";
    html += "<li><b>" + QObject::tr("Bones") +
            "</b>: " + QObject::tr("the rigid capsule skeleton the tracker drives") + "</li>";
    html += "<li><b>" + QObject::tr("Contacts") +
            "</b>: " + QObject::tr("where skin or bone touches a part, with the surface normal") +
            "</li>";
    html += "<li><b>" + QObject::tr("Grasp state") + "</b>: " +
            QObject::tr(
                "parts coloured grey (free), yellow (touched), green (grasped), blue "
                "(bound: held rigidly), orange (just released)") +
            "</li>";
    html += "<li><b>" + QObject::tr("Opposing pair") + "</b>: " +
            QObject::tr(
                "the two contacts whose normals oppose and so hold the part (magenta "
                "line), with their normals (yellow): why a part is held") +
            "</li></ul>";
    return html;
}

void showHelp(QWidget* parent) {
    auto* dialog = new QDialog(parent);
    dialog->setObjectName("help");
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(QObject::tr("HandsOn help"));
    auto* layout = new QVBoxLayout(dialog);
    auto* text = new QTextBrowser;
    text->setHtml(helpHtml());
    layout->addWidget(text);
    dialog->resize(640, 560);
    dialog->show();
}

void showAbout(QWidget* parent) {
    QMessageBox::about(
        parent, QObject::tr("About HandsOn"),
        QObject::tr(
            "<h3>HandsOn %1</h3><p>Assembly training with a physics-based virtual hand: a rigid "
            "capsule skeleton, a skinned mesh and physical particles on the skin, with an "
            "assisted grasp.</p><p>Qt %2 · VTK %3 · Eigen %4.%5.%6</p>")
            .arg(QString::fromStdString(records::appVersion()), qVersion(),
                 vtkVersion::GetVTKVersion())
            .arg(EIGEN_WORLD_VERSION)
            .arg(EIGEN_MAJOR_VERSION)
            .arg(EIGEN_MINOR_VERSION));
}

std::optional<std::pair<QString, double>> choosePartFile(QWidget* parent) {
    const QString file = QFileDialog::getOpenFileName(
        parent, QObject::tr("Import a part"), QString(),
        QObject::tr("CAD parts, meshes and scans (*.step *.stp *.iges *.igs *.stl *.obj *.ply "
                    "*.pcd);;All files (*)"));
    if (file.isEmpty()) return std::nullopt;
    if (isCadFile(file.toStdString())) return std::make_pair(file, 1.0);  // its own unit
    bool ok = false;
    const QStringList units = {QObject::tr("millimetres"), QObject::tr("metres"),
                               QObject::tr("inches")};
    const QString unit =
        QInputDialog::getItem(parent, QObject::tr("Import a part"), QObject::tr("The file's unit:"),
                              units, 0, false, &ok);
    if (!ok) return std::nullopt;
    return std::make_pair(file, unit == units[1] ? 1.0 : unit == units[2] ? 0.0254 : 0.001);
}

std::optional<AppSettings> chooseLrs(QWidget* parent, const AppSettings& s) {
    QDialog dialog(parent);
    dialog.setObjectName("lrsDialog");
    dialog.setWindowTitle(QObject::tr("Learning record store (xAPI)"));
    auto* form = new QFormLayout(&dialog);
    auto* url = new QLineEdit(s.lrsUrl);
    url->setPlaceholderText("https://lrs.example.com/data/xAPI/");
    auto* key = new QLineEdit(s.lrsKey);
    auto* secret = new QLineEdit(s.lrsSecret);
    secret->setEchoMode(QLineEdit::Password);
    auto* ca = new QLineEdit(s.lrsCaFile);
    ca->setPlaceholderText(QObject::tr("the system's certificate authorities"));
    auto* actor = new QComboBox;
    actor->addItem(QObject::tr("an account on this workstation"), "account");
    actor->addItem(QObject::tr("the trainee's e-mail address (their name)"), "mbox");
    actor->setCurrentIndex(s.lrsActor == "mbox" ? 1 : 0);
    auto* pseudo = new QCheckBox(QObject::tr("send pseudonyms, not names"));
    pseudo->setChecked(s.lrsPseudonymise);
    form->addRow(QObject::tr("xAPI endpoint (empty: none)"), url);
    form->addRow(QObject::tr("Key"), key);
    form->addRow(QObject::tr("Secret (kept in the system keyring)"), secret);
    form->addRow(QObject::tr("Certificate authority file (HTTPS)"), ca);
    form->addRow(QObject::tr("The trainee as"), actor);
    form->addRow(pseudo);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    AppSettings changed = s;
    changed.lrsUrl = url->text().trimmed();
    changed.lrsKey = key->text();
    changed.lrsSecret = secret->text();
    changed.lrsCaFile = ca->text().trimmed();
    changed.lrsActor = actor->currentData().toString();
    changed.lrsPseudonymise = pseudo->isChecked();
    return changed;
}

}  // namespace handson::gui
