// HandsOn, the trainer workstation. Without a display it says so and runs the headless demo.

#include <handson/records/TrialData.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "MainWindow.h"
#include "TrialController.h"

namespace {

bool haveDisplay() {
    const char* platform = std::getenv("QT_QPA_PLATFORM");
    if (platform && *platform) return true;  // offscreen, vnc, ...: the user chose
    const char* x = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (x && *x) || (wayland && *wayland);
}

/// The headless demo: handson-cli replay, beside this program.
int headlessDemo(const char* self) {
    std::fprintf(stderr,
                 "HandsOn: no display here ($DISPLAY is not set), so no window: running the "
                 "headless demo instead (handson-cli replay). Start HandsOn on a desktop, or "
                 "under xvfb-run, for the workstation.\n");
    std::string dir = self;
    const auto slash = dir.rfind('/');
    dir = slash == std::string::npos ? std::string(".") : dir.substr(0, slash);
    const std::string cli = dir + "/handson-cli";
    char replay[] = "replay";
    char* args[] = {const_cast<char*>(cli.c_str()), replay, nullptr};
    ::execv(cli.c_str(), args);
    std::fprintf(stderr, "HandsOn: cannot run %s\n", cli.c_str());
    return 1;
}

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--version") {
            std::printf("HandsOn %s\n", handson::records::appVersion().c_str());
            return 0;
        }
    }
    if (!haveDisplay()) {
        bool help = false;
        for (int i = 1; i < argc; ++i)
            help = help || std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h";
        if (!help) return headlessDemo(argv[0]);
        ::setenv("QT_QPA_PLATFORM", "offscreen", 1);  // the help needs no window
    }
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("HandsOn");
    QApplication::setApplicationName("HandsOn");
    QApplication::setApplicationVersion(QString::fromStdString(handson::records::appVersion()));

    QCommandLineParser parser;
    parser.setApplicationDescription(
        "HandsOn: assembly training with a physics-based virtual hand (the trainer workstation).");
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption scene("scene",
                                   "a built-in scene or a scene file (default: the last "
                                   "one, or workbench)",
                                   "NAME|FILE");
    const QCommandLineOption task("task", "the task to run", "ID");
    const QCommandLineOption input("input",
                                   "desktop (default), script (the task's reference), "
                                   "leap, openxr, a recording file, or a hand script "
                                   "file (.json)",
                                   "SOURCE");
    const QCommandLineOption db("db",
                                "the records: sqlite:PATH or postgresql://... (default: "
                                "the setting, $HANDSON_DB, or the user's file)",
                                "URL");
    const QCommandLineOption lang("lang", "en or zh_CN (default: the last choice)", "LANGUAGE");
    const QCommandLineOption screenshot(
        "screenshot", "save the window to FILE (PNG) once the scene is shown, and quit", "FILE");
    const QCommandLineOption at("at",
                                "with --screenshot: the input (a script or recording) played to "
                                "SECONDS first",
                                "SECONDS");
    parser.addOptions({scene, task, input, db, lang, screenshot, at});
    parser.process(app);

    handson::gui::LaunchOptions options;
    options.scene = parser.value(scene);
    options.task = parser.value(task);
    options.input = parser.isSet(input) ? parser.value(input) : "desktop";
    options.database = parser.value(db);
    options.language = parser.value(lang);
    handson::gui::MainWindow window(options);
    window.resize(1400, 880);
    window.show();
    if (parser.isSet(screenshot)) {
        const QString file = parser.value(screenshot);
        bool atOk = true;
        const double seconds = parser.isSet(at) ? parser.value(at).toDouble(&atOk) : -1.0;
        if (!atOk || (parser.isSet(at) && !(seconds >= 0.0))) {
            std::fprintf(stderr, "HandsOn: --at %s: not a time in seconds\n",
                         parser.value(at).toStdString().c_str());
            return 2;
        }
        auto* poll = new QTimer(&window);
        QObject::connect(poll, &QTimer::timeout, &window, [&window, file, poll, seconds] {
            static int ticks = 0;
            static bool sought = false;
            if (window.sceneLoading()) return;
            if (seconds >= 0.0 && !sought) {
                window.controller().setPaused(true);
                window.controller().seek(seconds);
                sought = true;
                ticks = 0;
                return;
            }
            if (window.controller().seeking() || ++ticks < 10) return;  // a few frames drawn
            poll->stop();
            const bool ok = window.grab().save(file);
            std::fprintf(ok ? stdout : stderr,
                         ok ? "HandsOn: saved %s\n" : "HandsOn: cannot save %s\n",
                         file.toStdString().c_str());
            QApplication::exit(ok ? 0 : 1);
        });
        poll->start(100);
    }
    return app.exec();
}
