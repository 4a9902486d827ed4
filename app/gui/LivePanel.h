#pragma once
// The live panel (bottom dock): view and simulation rates, contacts and what is held; the
// input device's state; the desktop hand's keys while it is the input.

#include <QWidget>

class QLabel;

namespace handson::gui {

class TrialController;

class LivePanel : public QWidget {
    Q_OBJECT
  public:
    explicit LivePanel(QWidget* parent = nullptr);
    void retranslate();
    void refresh(const TrialController& controller, double renderRate);
    /// What is on USB (found once, in the background), shown under the device.
    void setUsb(const QString& text);

  private:
    QLabel* live_ = nullptr;
    QLabel* device_ = nullptr;
    QLabel* keys_ = nullptr;
    QString usb_;
};

}  // namespace handson::gui
