#include <handson/display/Display.h>

#include <QByteArray>
#include <QProcess>
#include <QStandardPaths>
#include <QString>

#include <cstdlib>
#include <memory>

namespace handson {
namespace {

/// An Xvfb for this process, stopped when the process ends.
struct VirtualDisplay {
    std::unique_ptr<QProcess> process;
    ~VirtualDisplay() {
        if (process) {
            process->kill();
            process->waitForFinished(3000);
        }
    }
};

VirtualDisplay& virtualDisplay() {
    static VirtualDisplay display;
    return display;
}

}  // namespace

bool ensureDisplay(std::string* why) {
    if (const char* d = std::getenv("DISPLAY"); d && *d) return true;
    VirtualDisplay& vd = virtualDisplay();
    if (vd.process) return true;
    const QString xvfb = QStandardPaths::findExecutable("Xvfb");
    if (xvfb.isEmpty()) {
        if (why) *why = "no X display ($DISPLAY is not set) and no Xvfb to start (Debian: xvfb)";
        return false;
    }
    auto p = std::make_unique<QProcess>();
    p->setProcessChannelMode(QProcess::SeparateChannels);
    // -displayfd 1: Xvfb picks a free display and writes its number on stdout when ready
    p->start(xvfb, {"-displayfd", "1", "-screen", "0", "1920x1080x24", "-nolisten", "tcp"});
    if (!p->waitForStarted(5000)) {
        if (why) *why = "Xvfb would not start: " + p->errorString().toStdString();
        return false;
    }
    QByteArray number;
    while (!number.contains('\n')) {
        if (!p->waitForReadyRead(10000)) {
            if (why)
                *why =
                    "Xvfb did not report its display: " + p->readAllStandardError().toStdString();
            p->kill();
            p->waitForFinished(2000);
            return false;
        }
        number += p->readAllStandardOutput();
    }
    const QByteArray display = ":" + number.trimmed();
    ::setenv("DISPLAY", display.constData(), 1);
    vd.process = std::move(p);
    return true;
}

}  // namespace handson
