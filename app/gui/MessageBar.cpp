#include "MessageBar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>

namespace handson::gui {

MessageBar::MessageBar(QWidget* parent) : QFrame(parent) {
    setObjectName("messageBar");
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 8, 4);
    message_ = new QLabel;
    message_->setObjectName("message");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* close = new QPushButton("×");
    close->setFlat(true);
    close->setFixedWidth(28);
    connect(close, &QPushButton::clicked, this, &MessageBar::clear);
    layout->addWidget(message_, 1);
    layout->addWidget(close);
    hide();
}

void MessageBar::show(const QString& text, const QString& kind) {
    kind_ = kind;
    message_->setText(text);
    const char* style = kind == "error"     ? "background:#fbe3e1;color:#7a1712;"
                        : kind == "success" ? "background:#e1f5e4;color:#145c24;"
                                            : "background:#e3edfb;color:#173a7a;";
    setStyleSheet(QString("QFrame#messageBar{%1}").arg(style));
    QFrame::show();
}

void MessageBar::clear() {
    message_->clear();
    kind_.clear();
    hide();
}

QString MessageBar::text() const {
    return message_->text();
}

}  // namespace handson::gui
