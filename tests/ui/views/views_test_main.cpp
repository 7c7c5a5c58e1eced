// SPDX-License-Identifier: MIT
// GoogleTest main for widget tests: one QApplication for the whole binary, offscreen unless
// the caller chose a platform (the GL tests run under xvfb-run with xcb).
#include <QApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    if (!qEnvironmentVariableIsSet("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
