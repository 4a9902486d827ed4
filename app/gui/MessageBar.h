#pragma once
// The message bar over the scene view: what went wrong, what succeeded, what to know, in the
// colour of its kind ("error", "success", "info"), until it is closed or replaced.

#include <QFrame>
#include <QString>

class QLabel;

namespace handson::gui {

class MessageBar : public QFrame {
    Q_OBJECT
  public:
    explicit MessageBar(QWidget* parent = nullptr);
    void show(const QString& text, const QString& kind);
    void clear();
    QString text() const;
    const QString& kind() const { return kind_; }

  private:
    QLabel* message_ = nullptr;
    QString kind_;
};

}  // namespace handson::gui
