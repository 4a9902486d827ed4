#include "SecretStore.h"

#include <qt5keychain/keychain.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QHash>
#include <QMutex>
#include <QTimer>

#include <memory>

namespace handson::gui::secrets {
namespace {

constexpr int kTimeoutMs = 10000;  // a keyring that prompts nobody can answer

QString service() {
    const QString org = QCoreApplication::organizationName();
    return (org.isEmpty() ? QString("HandsOn") : org) + "/" + QCoreApplication::applicationName();
}

// secrets kept for this run where no keyring takes them
QHash<QString, QString>& memory() {
    static QHash<QString, QString> m;
    return m;
}

struct Done {
    bool finished = false;
    QKeychain::Error error = QKeychain::NoError;
    QString errorString, text;
};

/// Runs a job to its end (or the timeout) in a loop of its own.
std::shared_ptr<Done> run(QKeychain::Job* job, bool read) {
    auto done = std::make_shared<Done>();
    job->setInsecureFallback(false);
    job->setAutoDelete(true);  // it may outlive the timeout
    QEventLoop loop;
    QObject::connect(job, &QKeychain::Job::finished, &loop, [done, read, &loop](QKeychain::Job* j) {
        done->finished = true;
        done->error = j->error();
        done->errorString = j->errorString();
        if (read) done->text = static_cast<QKeychain::ReadPasswordJob*>(j)->textData();
        loop.quit();
    });
    QTimer::singleShot(kTimeoutMs, &loop, &QEventLoop::quit);
    job->start();
    if (!done->finished) loop.exec(QEventLoop::ExcludeUserInputEvents);
    if (!done->finished) {
        QObject::disconnect(job, nullptr, &loop, nullptr);
        done->error = QKeychain::OtherError;
        done->errorString = QString("the keyring did not answer in %1 s").arg(kTimeoutMs / 1000);
    }
    return done;
}

QString why(const Done& d) {
    switch (d.error) {
        case QKeychain::NoBackendAvailable:
            return "no system keyring runs (" + d.errorString + ")";
        case QKeychain::AccessDeniedByUser:
        case QKeychain::AccessDenied:
            return "the keyring refused (" + d.errorString + ")";
        default:
            return "the keyring failed (" + d.errorString + ")";
    }
}

}  // namespace

Outcome read(const QString& key) {
    Outcome o;
    auto* job = new QKeychain::ReadPasswordJob(service());
    job->setKey(key);
    const auto d = run(job, true);
    if (d->error == QKeychain::NoError) {
        o.ok = o.found = true;
        o.value = d->text;
    } else if (d->error == QKeychain::EntryNotFound) {
        o.ok = true;
    } else {
        o.error = why(*d);
        const auto it = memory().constFind(key);
        if (it != memory().constEnd()) {
            o.found = true;
            o.value = *it;
        }
    }
    return o;
}

Outcome write(const QString& key, const QString& value) {
    Outcome o;
    std::shared_ptr<Done> d;
    if (value.isEmpty()) {
        auto* job = new QKeychain::DeletePasswordJob(service());
        job->setKey(key);
        d = run(job, false);
        if (d->error == QKeychain::EntryNotFound) d->error = QKeychain::NoError;
    } else {
        auto* job = new QKeychain::WritePasswordJob(service());
        job->setKey(key);
        job->setTextData(value);
        d = run(job, false);
    }
    if (d->error == QKeychain::NoError) {
        o.ok = true;
        memory().remove(key);
    } else {
        o.error = why(*d);
        if (value.isEmpty())
            memory().remove(key);
        else
            memory().insert(key, value);
    }
    return o;
}

}  // namespace handson::gui::secrets
