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
    /// Looks once, in the background, for what is on USB, and shows it under the device.
    void startUsbScan();
    /// What the learning records' queue holds (the LRS, what waits, why).
    void setXapiStatus(const QString& text);
    /// An export being written ("" when none).
    void setExportStatus(const QString& text);
    /// A trial being saved ("" when none).
    void setSaveStatus(const QString& text);

  private:
    QLabel* live_ = nullptr;
    QLabel* device_ = nullptr;
    QLabel* keys_ = nullptr;
    QLabel* xapi_ = nullptr;
    QLabel* export_ = nullptr;
    QLabel* save_ = nullptr;
    QString usb_;
};

}  // namespace handson::gui
