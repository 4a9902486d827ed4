// main() for the records suites: one QCoreApplication (Qt SQL loads its drivers as plugins), the
// tests, then the PostgreSQL server of this process stopped while Qt is still there.

#include <gtest/gtest.h>

#include <QCoreApplication>

#include "../support/PostgresServer.h"

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    const int status = RUN_ALL_TESTS();
    handson::test::PostgresServer::shutdownShared();
    return status;
}
