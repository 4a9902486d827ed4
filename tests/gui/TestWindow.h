#pragma once
// What the workstation's Qt Test suites share: the window as a trainer opens it (the workbench,
// the desktop hand, a records file in the test's folder, English), and a main that gives each
// suite a display (Xvfb of its own when there is none) and settings of its own.

#include <handson/display/Display.h>

#include <QVTKOpenGLNativeWidget.h>
#include <QApplication>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest/QtTest>

#include <cstdio>
#include <memory>

#include "MainWindow.h"

namespace handson::test {

/// The window on the workbench with its records in `dir`, shown and exposed (not yet loaded).
inline std::unique_ptr<gui::MainWindow> openTestWindow(const QTemporaryDir& dir) {
    gui::LaunchOptions options;
    options.scene = "workbench";
    options.input = "desktop";
    options.database = "sqlite:" + dir.filePath("records.sqlite");
    options.language = "en";
    auto window = std::make_unique<gui::MainWindow>(options);
    window->resize(1280, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get())) return nullptr;
    return window;
}

/// Runs the suite `test` under a display, with settings in a folder of its own.
template <class Suite>
int runGuiSuite(const char* name, int argc, char** argv) {
    std::string why;
    if (!ensureDisplay(&why)) {
        std::fprintf(stderr, "%s: %s\n", name, why.c_str());
        return 1;
    }
    QTemporaryDir config;
    qputenv("XDG_CONFIG_HOME", config.path().toUtf8());  // the tests' own settings
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName("HandsOn-tests");
    QApplication::setApplicationName("HandsOn-tests");
    Suite test;
    return QTest::qExec(&test, argc, argv);
}

}  // namespace handson::test
