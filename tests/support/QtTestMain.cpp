// main() for GoogleTest suites that need a Qt event loop (trackers, sockets): one
// QCoreApplication for the whole process, then the tests.

#include <gtest/gtest.h>

#include <QCoreApplication>

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
