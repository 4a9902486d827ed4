#pragma once
// Small Qt helpers private to the records library.

#include <QCoreApplication>
#include <QString>
#include <QVariant>

#include <atomic>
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

}  // namespace handson::records
