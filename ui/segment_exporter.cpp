// SPDX-License-Identifier: MIT
#include "ui/segment_exporter.h"

#include "core/io/amc_writer.h"
#include "core/io/bvh_writer.h"
#include "core/io/cuts_writer.h"

#include <QDir>
#include <QMetaObject>
#include <QRegularExpression>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>

namespace motioncuts {

namespace {

QString sanitised(const QString& label)
{
    QString s = label.trimmed();
    s.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9._-]+")), QStringLiteral("-"));
    s.remove(QRegularExpression(QStringLiteral("^[-.]+|[-.]+$")));
    return s.isEmpty() ? QStringLiteral("segment") : s.left(48);
}

std::vector<int> motionIndices(const ExportRequest& request)
{
    if (!request.selected.empty())
        return request.selected;
    std::vector<int> all(request.segments.size());
    for (size_t i = 0; i < all.size(); ++i)
        all[i] = int(i);
    return all;
}

/// Name of the ASF written beside exported AMC files. findAsfFor() pairs "86_01_03_walk.amc"
/// with "86.asf" (the prefix before the first '_'), so that is the name to write.
QString asfName(const QString& baseName)
{
    return sanitised(baseName).section(QLatin1Char('_'), 0, 0) + QStringLiteral(".asf");
}

} // namespace

SegmentExporter::SegmentExporter(QObject* parent)
    : QObject(parent)
{
    qRegisterMetaType<ExportReport>();
    connect(&m_watcher, &QFutureWatcher<ExportReport>::finished, this, [this] { emit finished(m_watcher.result()); });
}

SegmentExporter::~SegmentExporter()
{
    m_cancel = true;
    m_watcher.waitForFinished();
}

QString SegmentExporter::segmentFileName(const QString& baseName, int index, const QString& label, const QString& extension)
{
    return QStringLiteral("%1_%2_%3.%4").arg(sanitised(baseName)).arg(index + 1, 2, 10, QLatin1Char('0')).arg(sanitised(label), extension);
}

QStringList SegmentExporter::plannedFiles(const ExportRequest& request)
{
    const QDir dir(request.folder);
    QStringList files;
    const QString base = sanitised(request.baseName);
    for (int i : motionIndices(request)) {
        const QString label = QString::fromStdString(request.segments[size_t(i)].label);
        if (request.amc)
            files << dir.absoluteFilePath(segmentFileName(request.baseName, i, label, QStringLiteral("amc")));
        if (request.bvh)
            files << dir.absoluteFilePath(segmentFileName(request.baseName, i, label, QStringLiteral("bvh")));
    }
    if (request.amc)
        files << dir.absoluteFilePath(asfName(request.baseName));
    if (request.cutsCsv)
        files << dir.absoluteFilePath(base + QStringLiteral("_cuts.csv"));
    if (request.cutsJson)
        files << dir.absoluteFilePath(base + QStringLiteral("_cuts.json"));
    if (request.audacity)
        files << dir.absoluteFilePath(base + QStringLiteral("_labels.txt"));
    return files;
}

ExportReport SegmentExporter::run(const ExportRequest& request, const std::function<bool(int, int)>& progress)
{
    ExportReport report;
    if (!request.clip) {
        report.errors << QObject::tr("No clip is open.");
        return report;
    }
    const Clip& clip = *request.clip;
    const QDir dir(request.folder);
    const WriteOptions options{request.overwrite};
    const QString base = sanitised(request.baseName);
    const std::vector<int> indices = motionIndices(request);
    const int total = int(indices.size()) * ((request.amc ? 1 : 0) + (request.bvh ? 1 : 0)) + (request.amc ? 1 : 0)
        + (request.cutsCsv ? 1 : 0) + (request.cutsJson ? 1 : 0) + (request.audacity ? 1 : 0);
    int done = 0;

    // Writes one file, recording success or the reason it failed; false when cancelled.
    auto attempt = [&](const QString& path, const std::function<void(const std::filesystem::path&)>& write) {
        if (progress && !progress(done, total)) {
            report.cancelled = true;
            return false;
        }
        try {
            write(std::filesystem::path(path.toStdString()));
            report.written << path;
        } catch (const std::exception& error) {
            report.errors << QObject::tr("%1: %2").arg(QDir::toNativeSeparators(path), QString::fromStdString(error.what()));
        }
        ++done;
        return true;
    };

    for (int i : indices) {
        const CutSegment& segment = request.segments[size_t(i)];
        const int firstRow = segment.firstFrame - clip.motion.firstFrame;
        const int lastRow = segment.lastFrame - clip.motion.firstFrame;
        const QString label = QString::fromStdString(segment.label);
        if (request.amc && !attempt(dir.absoluteFilePath(segmentFileName(request.baseName, i, label, QStringLiteral("amc"))),
                                    [&](const auto& path) { AmcWriter::write(path, clip, firstRow, lastRow, options); }))
            return report;
        if (request.bvh && !attempt(dir.absoluteFilePath(segmentFileName(request.baseName, i, label, QStringLiteral("bvh"))),
                                    [&](const auto& path) {
                                        BvhWriteOptions bvh;
                                        bvh.overwrite = request.overwrite;
                                        BvhWriter::write(path, clip, firstRow, lastRow, bvh);
                                    }))
            return report;
    }
    if (request.amc && !attempt(dir.absoluteFilePath(asfName(request.baseName)),
                                [&](const auto& path) { AmcWriter::copyAsf(path, clip, options); }))
        return report;
    if (request.cutsCsv && !attempt(dir.absoluteFilePath(base + QStringLiteral("_cuts.csv")),
                                    [&](const auto& path) { writeCutsCsv(path, request.segments, options); }))
        return report;
    if (request.cutsJson && !attempt(dir.absoluteFilePath(base + QStringLiteral("_cuts.json")),
                                     [&](const auto& path) { writeCutsJson(path, request.segments, request.jsonMetadata, options); }))
        return report;
    if (request.audacity && !attempt(dir.absoluteFilePath(base + QStringLiteral("_labels.txt")), [&](const auto& path) {
            writeAudacityLabels(path, request.segments, clip.motion.fps, options, clip.motion.firstFrame);
        }))
        return report;
    if (progress)
        progress(done, total);
    return report;
}

void SegmentExporter::start(const ExportRequest& request)
{
    m_cancel = false;
    m_watcher.setFuture(QtConcurrent::run([this, request] {
        return run(request, [this](int done, int total) {
            QMetaObject::invokeMethod(this, [this, done, total] { emit progress(done, total); }, Qt::QueuedConnection);
            return !m_cancel.load();
        });
    }));
}

} // namespace motioncuts
