#pragma once
// The trial panel (left dock): scene, task, trainee, method, input, trainee seed, speed, and the
// start and stop buttons. It holds the choices; the main window wires them to the controller.

#include <handson/core/Task.h>

#include <QString>
#include <QVariant>
#include <QWidget>

#include <optional>
#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace handson::gui {

class TrialPanel : public QWidget {
    Q_OBJECT
  public:
    explicit TrialPanel(QWidget* parent = nullptr);
    void retranslate();

    /// Shows the scene as chosen: its entry when built in (`name`), else one for its file.
    void showScene(const QString& name, const QString& title, const QString& file);
    void setTasks(const std::vector<Task>& tasks, const std::string& current);
    QString task() const;
    QString trainee() const;  ///< as typed, trimmed
    void setTraineeText(const QString& name);
    void setTrainees(const std::vector<QString>& names);
    void addTrainee(const QString& name);  ///< once
    void focusTrainee();
    void setTrialNumber(const QString& text);
    QString method() const;  ///< "ours", "physics", "gesture", "controller"
    void selectMethod(const QVariant& method);
    QString input() const;  ///< "desktop", "script", "recording", "leap", "openxr"
    void selectInput(const QString& input);
    /// The recording file given on the command line, once (then empty): what "recording" plays.
    QString takeRecording();
    void setRecording(const QString& file);
    std::optional<unsigned> seed() const;  ///< nothing when "—"
    double speed() const;                  ///< 1 real time ... 0 as fast as possible
    void selectSpeed(const QVariant& speed);
    /// While a trial runs only Stop can be pressed.
    void setTrialRunning(bool running);

  signals:
    void sceneChosen(const QString& nameOrFile);
    void taskChosen();
    void traineeChosen();
    void methodChosen();
    void inputChosen();
    void seedChanged();
    void speedChosen();
    void startClicked();
    void stopClicked();

  private:
    QComboBox* sceneBox_ = nullptr;
    QComboBox* taskBox_ = nullptr;
    QComboBox* traineeBox_ = nullptr;
    QLabel* trialNumber_ = nullptr;
    QComboBox* methodBox_ = nullptr;
    QComboBox* inputBox_ = nullptr;
    QSpinBox* seedBox_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QPushButton* startButton_ = nullptr;
    QPushButton* stopButton_ = nullptr;
    QString recording_;
};

}  // namespace handson::gui
