#pragma once
// Small Qt helpers private to the records library.

#include <QCoreApplication>
#include <QSaveFile>
#include <QString>
#include <QVariant>

#include <atomic>
#include <stdexcept>
#include <string>

namespace handson::records {

inline QString q(const std::string& text) {
    return QString::fromStdString(text);
}
inline std::string s(const QVariant& v) {
    return v.toString().toStdString();
}

/// Qt SQL loads its drivers as plugins, which needs an application object. Programs make their
/// own (handson-cli and the GUI do, first thing); a program that has none gets one here.
inline void ensureQtApplication() {
    if (QCoreApplication::instance()) return;
    static int argc = 1;
    static char name[] = "handson";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);
}

/// A connection name no other Connection in the process has.
inline QString uniqueConnectionName(const char* what) {
    static std::atomic<int> counter{0};
    return QString("handson-%1-%2").arg(what).arg(++counter);
}

/// Writes `content` to `path` whole or not at all (a temporary file renamed into place).
/// Throws std::runtime_error naming the file, `what` first ("export", "report").
inline void writeWhole(const char* what, const QString& path, const std::string& content) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) ||
        file.write(content.data(), static_cast<qint64>(content.size())) !=
            static_cast<qint64>(content.size()) ||
        !file.commit()) {
        throw std::runtime_error(std::string(what) + ": cannot write " + path.toStdString() + ": " +
                                 file.errorString().toStdString());
    }
}

}  // namespace handson::records
