#include "Dialogs.h"

#include <handson/devices/DesktopHand.h>

#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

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

}  // namespace handson::gui
