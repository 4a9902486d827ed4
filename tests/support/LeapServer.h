#pragma once
// A Leap Motion tracking service stand-in for tests: a real QWebSocketServer on loopback that
// sends what the test tells it (text and binary messages) and can go away and come back.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>
#include <QWebSocket>
#include <QWebSocketServer>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace handson::test {

/// Runs the event loop for `ms` milliseconds.
inline void spin(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

/// Runs the event loop until `done()` or `timeoutMs`; returns done().
inline bool spinUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        if (!done()) spin(1);
    }
    return done();
}

class LeapServer {
  public:
    LeapServer() { listen(0); }
    ~LeapServer() { close(); }

    bool listen(quint16 port) {
        server_ = std::make_unique<QWebSocketServer>("test leap service",
                                                     QWebSocketServer::NonSecureMode);
        QObject::connect(server_.get(), &QWebSocketServer::newConnection, server_.get(), [this] {
            while (QWebSocket* c = server_->nextPendingConnection()) {
                QObject::connect(c, &QWebSocket::textMessageReceived, c,
                                 [this](const QString& m) { received.push_back(m.toStdString()); });
                clients_.push_back(c);
                ++connections;
            }
        });
        if (!server_->listen(QHostAddress::LocalHost, port)) return false;
        port_ = server_->serverPort();
        return true;
    }
    /// Closes every connection and stops listening (the service went away).
    void close() {
        for (QWebSocket* c : clients_) {
            c->abort();
            c->deleteLater();
        }
        clients_.clear();
        if (server_) server_->close();
        server_.reset();
    }
    bool hasClient() const { return !clients_.empty(); }
    void send(const std::string& text) {
        for (QWebSocket* c : clients_)
            c->sendTextMessage(QString::fromStdString(text));
    }
    void sendBinary(const std::string& bytes) {
        for (QWebSocket* c : clients_)
            c->sendBinaryMessage(QByteArray(bytes.data(), static_cast<int>(bytes.size())));
    }
    quint16 port() const { return port_; }
    std::string url() const { return "ws://127.0.0.1:" + std::to_string(port_) + "/v6.json"; }

    int connections = 0;
    std::vector<std::string> received;  ///< what clients sent (the toggles)

  private:
    std::unique_ptr<QWebSocketServer> server_;
    std::vector<QWebSocket*> clients_;
    quint16 port_ = 0;
};

}  // namespace handson::test
