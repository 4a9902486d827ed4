#pragma once
// The small windows of the workstation: the questionnaire after a trial, the trainer's sign-in,
// the learning record store's settings, the help page and the about box.

#include <handson/records/Records.h>

#include <QDialog>

#include <array>
#include <optional>
#include <utility>

#include "AppSettings.h"

class QLineEdit;
class QPlainTextEdit;
class QSlider;
class QLabel;

namespace handson::gui {

/// The paper's four items, 0-10, and a comment.
class QuestionnaireDialog : public QDialog {
    Q_OBJECT
  public:
    explicit QuestionnaireDialog(QWidget* parent = nullptr);
    records::Questionnaire answers() const;
    /// For the tests and for keyboard users: set an item (0..3) to a value.
    void setAnswer(int item, int value);
    void setComment(const QString& text);

  private:
    std::array<QSlider*, 4> sliders_{};
    std::array<QLabel*, 4> values_{};
    QPlainTextEdit* comment_ = nullptr;
};

class TrainerDialog : public QDialog {
    Q_OBJECT
  public:
    explicit TrainerDialog(QWidget* parent = nullptr);
    QString name() const;
    QString password() const;
    void setName(const QString& name);
    void setPassword(const QString& password);

  private:
    QLineEdit* name_ = nullptr;
    QLineEdit* password_ = nullptr;
};

/// The desktop hand's keys and what the overlays show.
QString helpHtml();
/// The help page (helpHtml), a window of its own.
void showHelp(QWidget* parent);
void showAbout(QWidget* parent);

/// File > Import a part: the file, and the metres a unit of it (asked for a mesh or scan; a
/// STEP or IGES file says its own). None when cancelled.
std::optional<std::pair<QString, double>> choosePartFile(QWidget* parent);

/// File > Learning record store: the LRS's endpoint, key, secret, certificate authority,
/// actor and pseudonyms, from `current`. The settings changed, or none when cancelled.
std::optional<AppSettings> chooseLrs(QWidget* parent, const AppSettings& current);

}  // namespace handson::gui
