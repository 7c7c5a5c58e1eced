// SPDX-License-Identifier: MIT
// A second editor for recovery_store_test: it holds a recovery slot in its own process until
// the test kills it (SIGKILL, a crash) or closes its stdin.
//
//   recovery_store_helper save <folder> <title> [k]   opens a slot, saves the sample project,
//                                                      prints "saved <id>"
//   recovery_store_helper claim <folder> <id>          prints "claimed <id>" or "refused <id>"
//
// Then it waits for end of input on stdin and exits without discarding.
#include "tests/ui/session/sample_recovery_project.h"
#include "ui/session/recovery_store.h"

#include <QCoreApplication>

#include <cstdio>
#include <exception>

using namespace motioncuts;

int main(int argc, char* argv[])
{
    QCoreApplication app(argc, argv);
    const QStringList args = app.arguments();
    if (args.size() < 4 || (args[1] != QLatin1String("save") && args[1] != QLatin1String("claim"))) {
        std::fprintf(stderr, "usage: %s save <folder> <title> [k] | claim <folder> <id>\n", argv[0]);
        return 2;
    }
    try {
        RecoveryStore store(args[2]);
        if (args[1] == QLatin1String("save")) {
            store.save(test::sampleRecoveryProject(args.size() > 4 ? args[4].toInt() : 4), args[3]);
            std::printf("saved %s\n", qPrintable(store.id()));
        } else {
            const bool claimed = store.claim(args[3]);
            std::printf("%s %s\n", claimed ? "claimed" : "refused", qPrintable(args[3]));
        }
        std::fflush(stdout);
        while (std::getchar() != EOF) { }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 1;
    }
    return 0;
}
