#pragma once
// A thread of its own that runs jobs one after another, in the order given (the learning
// records' LRS requests, the records' trial saves): what a database connection opened there
// needs, since Qt's SQL connections belong to the thread that opened them. A job hands its
// result back to the window with reply(). Closing runs the jobs still queued, then `last`
// (where a connection opened there is closed), and waits for them.

#include <QMetaObject>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QThread>

#include <functional>
#include <utility>

namespace handson::gui {

class SerialThread {
  public:
    explicit SerialThread(const QString& name) {
        thread_.setObjectName(name);
        worker_ = new QObject;
        worker_->moveToThread(&thread_);
        QObject::connect(&thread_, &QThread::finished, worker_, &QObject::deleteLater);
        thread_.start();
    }
    ~SerialThread() { close({}); }
    SerialThread(const SerialThread&) = delete;
    SerialThread& operator=(const SerialThread&) = delete;

    /// Runs `job` on the thread, after those posted before it.
    void post(std::function<void()> job) {
        QMetaObject::invokeMethod(worker_, std::move(job), Qt::QueuedConnection);
    }
    /// Runs `then` on `receiver`'s thread (the window's), unless `receiver` is gone: what a job
    /// calls to hand its result back.
    template <class Receiver>
    static void reply(const QPointer<Receiver>& receiver, std::function<void(Receiver&)> then) {
        if (!receiver) return;
        QMetaObject::invokeMethod(
            receiver.data(),
            [receiver, then = std::move(then)] {
                if (Receiver* r = receiver.data()) then(*r);
            },
            Qt::QueuedConnection);
    }
    /// Runs what is queued, then `last` on the thread, and ends it (once).
    void close(std::function<void()> last) {
        if (!thread_.isRunning()) return;
        post([last = std::move(last)] {
            if (last) last();
            QThread::currentThread()->quit();
        });
        thread_.wait();
    }

  private:
    QThread thread_;
    QObject* worker_ = nullptr;
};

}  // namespace handson::gui
