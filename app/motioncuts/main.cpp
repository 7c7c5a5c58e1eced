// SPDX-License-Identifier: MIT
// motioncuts [CLIP.amc | CLIP.bvh | PROJECT.mcproj] [--sigma S] [--k K] [--gt FILE]
//            [--screenshot FILE] [--benchmark-response [--repeat N]]

#include "ui/dialogs/console_dialogs.h"
#include "ui/data_paths.h"
#include "ui/main_window.h"
#include "ui/session/editor_session.h"
#include "ui/session/recovery_store.h"
#include "ui/panels/parameter_panel.h"
#include "app/motioncuts/library_benchmark.h"
#include "app/motioncuts/response_benchmark.h"
#include "app/motioncuts/screenshot_runner.h"
#include "core/engine/heap_reuse.h"

#include <QApplication>
#include <QByteArray>
#include <QCoreApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QScreen>
#include <QTextStream>
#include <QTimer>

#include <algorithm>

namespace {

/// The editor's options; shared by the display-less --help/--version path and the GUI.
void describeOptions(QCommandLineParser& parser)
{
    parser.setApplicationDescription(QStringLiteral("Segment motion capture into behaviours with normalized cuts."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"), QStringLiteral("AMC or BVH clip, or .mcproj project, to open"), QStringLiteral("[file]"));
    parser.addOptions({
        {QStringLiteral("sigma"), QStringLiteral("Sigma in working frames."), QStringLiteral("S")},
        {QStringLiteral("k"), QStringLiteral("Number of segments."), QStringLiteral("K")},
        {QStringLiteral("gt"), QStringLiteral("Ground-truth table or cuts CSV."), QStringLiteral("FILE")},
        {QStringLiteral("library"), QStringLiteral("Open DIR as a clip library (segmented in the background)."), QStringLiteral("DIR")},
        {QStringLiteral("screenshot"), QStringLiteral("Render the window to FILE once segmented, then exit."), QStringLiteral("FILE")},
        {QStringLiteral("benchmark-response"), QStringLiteral("Time sigma change -> cuts on screen, print, exit.")},
        {QStringLiteral("benchmark-library"), QStringLiteral("Segment DIR as a library; print clips/s and the GUI's longest stall, exit."), QStringLiteral("DIR")},
        {QStringLiteral("repeat"), QStringLiteral("Benchmark samples (default 10)."), QStringLiteral("N"), QStringLiteral("10")},
    });
}

void setApplicationNames()
{
    QCoreApplication::setOrganizationName(QStringLiteral("MotionCuts"));
    QCoreApplication::setApplicationName(QStringLiteral("MotionCuts"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MOTIONCUTS_APP_VERSION));
}

} // namespace

int main(int argc, char* argv[])
{
    motioncuts::reuseFreedHeapMemory(); // every sigma change allocates W anew
    // --help and --version must work without a display, so they are answered before any
    // GUI object exists (QCommandLineParser::process exits after printing them).
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        if (arg == "--help" || arg == "-h" || arg == "--help-all" || arg == "--version" || arg == "-v") {
            QCoreApplication core(argc, argv);
            setApplicationNames();
            QCommandLineParser parser;
            describeOptions(parser);
            parser.process(core);
            return 0;
        }
    }

    QApplication app(argc, argv);
    setApplicationNames();
    QCommandLineParser parser;
    describeOptions(parser);
    parser.process(app);
    const QString sigma = QStringLiteral("sigma"), k = QStringLiteral("k"), groundTruth = QStringLiteral("gt"),
                  screenshot = QStringLiteral("screenshot"), benchmark = QStringLiteral("benchmark-response"),
                  repeat = QStringLiteral("repeat"), library = QStringLiteral("library");

    const QString benchmarkLibrary = QStringLiteral("benchmark-library");
    const bool unattended = parser.isSet(screenshot) || parser.isSet(benchmark) || parser.isSet(benchmarkLibrary);
    motioncuts::ConsoleDialogs consoleDialogs;
    motioncuts::MainWindow::Options options;
    options.restoreSettings = !unattended;
    if (unattended)
        options.dialogs = &consoleDialogs;
    else
        options.recoveryFolder = motioncuts::RecoveryStore::defaultFolder(); // unattended runs leave no copies
    motioncuts::MainWindow window(options);

    QString file = parser.positionalArguments().value(0);
    QString truth = parser.value(groundTruth);
    if (file.isEmpty() && unattended && !parser.isSet(library)) {
        // No clip given: the bundled demo, with its ground truth.
        file = motioncuts::DataPaths::demoClip();
        if (truth.isEmpty())
            truth = motioncuts::DataPaths::demoGroundTruth();
        if (file.isEmpty())
            QTextStream(stderr) << "motioncuts: the demo clip data/demo.amc was not found\n";
    }

    motioncuts::SegmentationParams params = window.session()->params();
    bool ok = true;
    if (parser.isSet(sigma))
        params.sigmaFrames = parser.value(sigma).toDouble(&ok);
    if (ok && parser.isSet(k))
        params.k = parser.value(k).toInt(&ok);
    if (!ok) {
        QTextStream(stderr) << "motioncuts: --sigma and --k need numbers\n";
        return 2;
    }

    if (unattended) {
        const QSize screen = window.screen() ? window.screen()->availableSize() : QSize(1600, 1000);
        window.resize(std::min(1600, screen.width()), std::min(1000, screen.height()));
    }
    motioncuts::ScreenshotRunner* runner = nullptr;
    if (parser.isSet(screenshot))
        runner = new motioncuts::ScreenshotRunner(&window, parser.value(screenshot),
                                                  parser.isSet(library) && file.isEmpty() ? motioncuts::ScreenshotRunner::Wait::Library
                                                                                          : motioncuts::ScreenshotRunner::Wait::Segmentation);
    else if (parser.isSet(benchmark))
        new motioncuts::ResponseBenchmark(&window, parser.value(repeat).toInt());
    window.show();
    if (parser.isSet(benchmarkLibrary)) {
        new motioncuts::LibraryBenchmark(&window, parser.value(benchmarkLibrary));
        return QApplication::exec();
    }

    // Parameters before the clip, so the first run already uses them.
    window.session()->setParams(params);
    // A session that died with unsaved edits comes first: restoring it replaces the file
    // named on the command line.
    if (window.offerRecovery())
        return QApplication::exec();
    // openAny() only starts reading a clip (it opens on a worker); the screenshot runner
    // waits for clipOpened and the first segmentation, or captures a failed open.
    bool opened = false;
    if (parser.isSet(library))
        opened = window.openLibrary(parser.value(library));
    if (!file.isEmpty())
        opened = window.session()->openAny(file);
    if (!truth.isEmpty())
        window.session()->openGroundTruth(truth);
    if (!opened && runner)
        QTimer::singleShot(500, runner, &motioncuts::ScreenshotRunner::captureAndQuit);
    else if (!opened && parser.isSet(benchmark))
        return 1;
    return QApplication::exec();
}
