#include "TrialPanel.h"

#include <handson/scenes/Resources.h>

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace handson::gui {
namespace {

QString qs(const std::string& s) {
    return QString::fromStdString(s);
}

const char* const kMethods[] = {"ours", "physics", "gesture", "controller"};
const char* const kInputs[] = {"desktop", "script", "recording", "leap", "openxr"};
const double kSpeeds[] = {1.0, 2.0, 4.0, 8.0, 0.0};

void select(QComboBox* box, const QVariant& value) {
    const int i = box->findData(value);
    if (i >= 0) box->setCurrentIndex(i);
}

}  // namespace

TrialPanel::TrialPanel(QWidget* parent) : QWidget(parent) {
    setObjectName("trialPanel");
    auto* form = new QFormLayout(this);
    sceneBox_ = new QComboBox;
    sceneBox_->setObjectName("sceneBox");
    for (const std::string& name : builtInScenes())
        sceneBox_->addItem(qs(name), qs(name));
    connect(sceneBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this](int i) { emit sceneChosen(sceneBox_->itemData(i).toString()); });
    taskBox_ = new QComboBox;
    taskBox_->setObjectName("taskBox");
    connect(taskBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { emit taskChosen(); });
    traineeBox_ = new QComboBox;
    traineeBox_->setObjectName("traineeBox");
    traineeBox_->setEditable(true);
    traineeBox_->setInsertPolicy(QComboBox::NoInsert);
    connect(traineeBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { emit traineeChosen(); });
    trialNumber_ = new QLabel;
    trialNumber_->setObjectName("trialNumber");
    methodBox_ = new QComboBox;
    methodBox_->setObjectName("methodBox");
    for (const char* m : kMethods)
        methodBox_->addItem(m, QString(m));
    connect(methodBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { emit methodChosen(); });
    inputBox_ = new QComboBox;
    inputBox_->setObjectName("inputBox");
    for (const char* m : kInputs)
        inputBox_->addItem(m, QString(m));
    connect(inputBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { emit inputChosen(); });
    seedBox_ = new QSpinBox;
    seedBox_->setObjectName("seedBox");
    seedBox_->setRange(0, 100000);
    seedBox_->setSpecialValueText("—");
    connect(seedBox_, QOverload<int>::of(&QSpinBox::valueChanged), this,
            [this] { emit seedChanged(); });
    speedBox_ = new QComboBox;
    speedBox_->setObjectName("speedBox");
    for (double s : kSpeeds)
        speedBox_->addItem("", s);
    connect(speedBox_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { emit speedChosen(); });
    startButton_ = new QPushButton;
    startButton_->setObjectName("startButton");
    connect(startButton_, &QPushButton::clicked, this, &TrialPanel::startClicked);
    stopButton_ = new QPushButton;
    stopButton_->setObjectName("stopButton");
    stopButton_->setEnabled(false);
    connect(stopButton_, &QPushButton::clicked, this, &TrialPanel::stopClicked);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(startButton_);
    buttons->addWidget(stopButton_);
    form->addRow("scene", sceneBox_);
    form->addRow("task", taskBox_);
    form->addRow("trainee", traineeBox_);
    form->addRow("", trialNumber_);
    form->addRow("method", methodBox_);
    form->addRow("input", inputBox_);
    form->addRow("seed", seedBox_);
    form->addRow("speed", speedBox_);
    form->addRow(buttons);
}

void TrialPanel::retranslate() {
    auto* form = qobject_cast<QFormLayout*>(layout());
    const QString labels[] = {tr("Scene"),  tr("Task"),  tr("Trainee"),      QString(),
                              tr("Method"), tr("Input"), tr("Trainee seed"), tr("Speed")};
    for (int row = 0; row < 8; ++row) {
        if (auto* item = form->itemAt(row, QFormLayout::LabelRole)) {
            if (auto* label = qobject_cast<QLabel*>(item->widget())) label->setText(labels[row]);
        }
    }
    traineeBox_->lineEdit()->setPlaceholderText(tr("the trainee's name"));
    const QString methods[] = {tr("Ours: particles and assisted grasp"), tr("Physics only"),
                               tr("Gesture binding"), tr("Controller grab")};
    for (int i = 0; i < 4; ++i)
        methodBox_->setItemText(i, methods[i]);
    const QString inputs[] = {tr("Desktop hand (mouse and keys)"), tr("Hand script (reference)"),
                              tr("Recording…"), tr("Leap Motion"), tr("OpenXR (Vive)")};
    for (int i = 0; i < 5; ++i)
        inputBox_->setItemText(i, inputs[i]);
    const QString speeds[] = {tr("real time"), tr("2×"), tr("4×"), tr("8×"),
                              tr("as fast as possible")};
    for (int i = 0; i < 5; ++i)
        speedBox_->setItemText(i, speeds[i]);
    seedBox_->setToolTip(tr("A synthetic trainee: the script varied by this seed (— : none)"));
    startButton_->setText(tr("Start trial"));
    stopButton_->setText(tr("Stop"));
}

void TrialPanel::showScene(const QString& name, const QString& title, const QString& file) {
    const int i = sceneBox_->findData(name);
    if (i >= 0) {
        sceneBox_->setCurrentIndex(i);
    } else {
        sceneBox_->addItem(title, file);
        sceneBox_->setCurrentIndex(sceneBox_->count() - 1);
    }
}

void TrialPanel::setTasks(const std::vector<Task>& tasks, const std::string& current) {
    taskBox_->clear();
    for (const Task& t : tasks)
        taskBox_->addItem(qs(t.title), qs(t.id));
    taskBox_->setCurrentIndex(taskBox_->findData(qs(current)));
}

QString TrialPanel::task() const {
    return taskBox_->currentData().toString();
}

QString TrialPanel::trainee() const {
    return traineeBox_->currentText().trimmed();
}

void TrialPanel::setTraineeText(const QString& name) {
    traineeBox_->setEditText(name);
}

void TrialPanel::setTrainees(const std::vector<QString>& names) {
    traineeBox_->clear();
    for (const QString& n : names)
        traineeBox_->addItem(n);
}

void TrialPanel::addTrainee(const QString& name) {
    if (traineeBox_->findText(name) < 0) traineeBox_->addItem(name);
}

void TrialPanel::focusTrainee() {
    traineeBox_->setFocus();
}

void TrialPanel::setTrialNumber(const QString& text) {
    trialNumber_->setText(text);
}

QString TrialPanel::method() const {
    return methodBox_->currentData().toString();
}

void TrialPanel::selectMethod(const QVariant& method) {
    select(methodBox_, method);
}

QString TrialPanel::input() const {
    return inputBox_->currentData().toString();
}

void TrialPanel::selectInput(const QString& input) {
    select(inputBox_, input);
}

QString TrialPanel::takeRecording() {
    QString file = recording_;
    recording_.clear();
    return file;
}

void TrialPanel::setRecording(const QString& file) {
    recording_ = file;
}

std::optional<unsigned> TrialPanel::seed() const {
    return seedBox_->value() > 0 ? std::optional<unsigned>(static_cast<unsigned>(seedBox_->value()))
                                 : std::nullopt;
}

double TrialPanel::speed() const {
    return speedBox_->currentData().toDouble();
}

void TrialPanel::selectSpeed(const QVariant& speed) {
    select(speedBox_, speed);
}

void TrialPanel::setTrialRunning(bool running) {
    startButton_->setEnabled(!running);
    stopButton_->setEnabled(running);
    methodBox_->setEnabled(!running);
    inputBox_->setEnabled(!running);
    sceneBox_->setEnabled(!running);
    taskBox_->setEnabled(!running);
}

}  // namespace handson::gui
