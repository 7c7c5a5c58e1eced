// SPDX-License-Identifier: MIT
// GoogleTest main for GUI tests: one QApplication for the whole binary, settings isolated.
#include "tests/support/shared_data.h"

#include <QApplication>
#include <QStandardPaths>

#include <cstdio>
#include <cstdlib>

int main(int argc, char* argv[])
{
    if (std::getenv("MOTIONCUTS_NO_XVFB")) {
        if (motioncuts::test::runningInCi()) {
            std::fprintf(stderr, "CI=true but xvfb-run is missing; GUI tests need it\n");
            return 1;
        }
        std::fprintf(stderr, "xvfb-run not found: skipping this GUI test (install xvfb to run it)\n");
        return 77;
    }
    QStandardPaths::setTestModeEnabled(true); // QSettings go to a test location
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("MotionCutsTests"));
    QApplication::setApplicationName(QStringLiteral("MotionCutsTests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
