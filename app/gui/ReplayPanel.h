#pragma once
// The replay row under the trials list: replay the chosen trial, pause it, seek in it. A seek
// runs in the background (TrialController::seek): the window stays responsive while it works.

#include <QWidget>

class QPushButton;
class QSlider;

namespace handson::gui {

class TrialController;

class ReplayPanel : public QWidget {
    Q_OBJECT
  public:
    explicit ReplayPanel(TrialController& controller, QWidget* parent = nullptr);
    void retranslate();
    /// A replay of `seconds` begins: the slider spans it, playing.
    void begin(double seconds);
    /// Follows the controller's playhead (unless the slider is held).
    void follow();

  signals:
    void replayClicked();

  private:
    TrialController& controller_;
    QPushButton* replayButton_ = nullptr;
    QPushButton* pauseButton_ = nullptr;
    QSlider* seekSlider_ = nullptr;
};

}  // namespace handson::gui
