// SPDX-License-Identifier: MIT
#include "ui/workers/segment_exporter.h"

#include "core/io/amc_writer.h"
#include "core/io/atomic_file_set.h"
#include "core/io/bvh_writer.h"
#include "core/io/cuts_writer.h"
#include "ui/workers/background_pool.h"

#include <QDir>
#include <QFile>
#include <QMetaObject>
#include <QRegularExpression>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <filesystem>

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
    m_jobs.cancel();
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
    const QString base = sanitised(request.baseName);
    const std::vector<int> indices = motionIndices(request);
    const int total = int(indices.size()) * ((request.amc ? 1 : 0) + (request.bvh ? 1 : 0)) + (request.amc ? 1 : 0)
        + (request.cutsCsv ? 1 : 0) + (request.cutsJson ? 1 : 0) + (request.audacity ? 1 : 0) + 1; // + the renames
    int done = 0;

    // All or nothing: every file is written under a temporary name, then all are renamed;
    // a failure (or a cancel) anywhere leaves the folder as it was.
    AtomicFileSet files(request.overwrite);
    QStringList planned;
    QString current;
    // Writes one file's text under its temporary name; false when cancelled.
    auto add = [&](const QString& name, const std::function<std::string()>& text) {
        if (progress && !progress(done, total))
            return false;
        current = dir.absoluteFilePath(name);
        files.add(std::filesystem::path(QFile::encodeName(current).toStdString()), text());
        planned << current;
        ++done;
        return true;
    };
    auto writeAll = [&] {
        for (int i : indices) {
            const CutSegment& segment = request.segments[size_t(i)];
            const int firstRow = segment.firstFrame - clip.motion.firstFrame;
            const int lastRow = segment.lastFrame - clip.motion.firstFrame;
            const QString label = QString::fromStdString(segment.label);
            if (request.amc && !add(segmentFileName(request.baseName, i, label, QStringLiteral("amc")),
                                    [&] { return AmcWriter::format(clip, firstRow, lastRow); }))
                return false;
            if (request.bvh && !add(segmentFileName(request.baseName, i, label, QStringLiteral("bvh")),
                                    [&] { return BvhWriter::format(clip, firstRow, lastRow); }))
                return false;
        }
        if (request.amc && !add(asfName(request.baseName), [&] { return AmcWriter::asfText(clip); }))
            return false;
        if (request.cutsCsv && !add(base + QStringLiteral("_cuts.csv"), [&] { return formatCutsCsv(request.segments); }))
            return false;
        if (request.cutsJson && !add(base + QStringLiteral("_cuts.json"),
                                     [&] { return formatCutsJson(request.segments, request.jsonMetadata); }))
            return false;
        if (request.audacity && !add(base + QStringLiteral("_labels.txt"), [&] {
                return formatAudacityLabels(request.segments, clip.motion.fps, clip.motion.firstFrame);
            }))
            return false;
        if (progress && !progress(done, total))
            return false;
        current.clear(); // the writer's messages name the file a rename failed on
        files.commit();
        return true;
    };
    try {
        if (!writeAll()) {
            report.cancelled = true;
            return report;
        }
    } catch (const std::exception& error) {
        const QString what = QString::fromStdString(error.what());
        // The writers name the file in their messages; a refused format does not.
        report.errors << (current.isEmpty() || what.contains(current)
                              ? what
                              : QObject::tr("%1: %2").arg(QDir::toNativeSeparators(current), what));
        return report;
    }
    report.written = planned;
    if (progress)
        progress(total, total);
    return report;
}

void SegmentExporter::start(const ExportRequest& request)
{
    const std::uint64_t job = m_jobs.start();
    m_watcher.setFuture(QtConcurrent::run(backgroundPool(), [this, request, job] {
        return run(request, [this, job](int done, int total) {
            QMetaObject::invokeMethod(this, [this, done, total] { emit progress(done, total); }, Qt::QueuedConnection);
            return m_jobs.isCurrent(job); // cancel() or a destroyed exporter stops it
        });
    }));
}

} // namespace motioncuts
