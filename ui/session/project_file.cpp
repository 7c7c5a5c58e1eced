// SPDX-License-Identifier: MIT
#include "ui/session/project_file.h"

#include "core/io/atomic_file_writer.h"
#include "core/io/parse_error.h"
#include "core/io/text_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <filesystem>
#include <string_view>
#include <stdexcept>

namespace motioncuts {

namespace {

constexpr int FormatVersion = 1;

QString resolved(const QString& projectPath, const QString& path)
{
    if (path.isEmpty() || QFileInfo(path).isAbsolute())
        return path;
    return QFileInfo(projectPath).absoluteDir().absoluteFilePath(path);
}

} // namespace

void ProjectFile::save(const QString& path) const
{
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("motioncuts-project");
    root[QStringLiteral("version")] = FormatVersion;
    root[QStringLiteral("clip")] = clipPath;
    if (!skeletonPath.isEmpty())
        root[QStringLiteral("asf")] = skeletonPath;
    QJsonObject p;
    p[QStringLiteral("method")] = QString::fromUtf8(methodName(params.method).data(), qsizetype(methodName(params.method).size()));
    p[QStringLiteral("feature_set")] = QString::fromUtf8(featureSetName(params.featureSet).data(), qsizetype(featureSetName(params.featureSet).size()));
    p[QStringLiteral("working_fps")] = params.workingFps;
    p[QStringLiteral("sigma_frames")] = params.sigmaFrames;
    p[QStringLiteral("k")] = params.k;
    p[QStringLiteral("auto_sigma")] = params.autoSigma;
    p[QStringLiteral("auto_k")] = params.autoK;
    p[QStringLiteral("min_segment_seconds")] = params.minSegmentSeconds;
    p[QStringLiteral("feature_window_seconds")] = params.featureWindowSeconds;
    p[QStringLiteral("refine_cuts")] = params.refineCuts;
    root[QStringLiteral("params")] = p;
    QJsonArray cutArray, labelArray, nameArray;
    for (int c : cuts.cuts)
        cutArray.append(c);
    for (int l : cuts.labels)
        labelArray.append(l);
    for (const QString& n : cuts.names)
        nameArray.append(n);
    root[QStringLiteral("cuts")] = cutArray;
    root[QStringLiteral("labels")] = labelArray;
    root[QStringLiteral("names")] = nameArray;
    root[QStringLiteral("hand_edited")] = handEdited;
    if (!groundTruthPath.isEmpty())
        root[QStringLiteral("ground_truth")] = groundTruthPath;
    root[QStringLiteral("tolerance_seconds")] = toleranceSeconds;

    // Through the core's writer (not QSaveFile) so a save fails the way every export does,
    // names the reason in plain words, and goes through the same fault-injection seam.
    const QByteArray json = QJsonDocument(root).toJson(QJsonDocument::Indented);
    AtomicFileWriter::writeFile(std::filesystem::path(QFile::encodeName(path).toStdString()),
                                std::string_view(json.constData(), size_t(json.size())), /*overwrite=*/true);
}

ProjectFile ProjectFile::load(const QString& path)
{
    const std::string stdPath = path.toStdString();
    // A FIFO would block open() until a writer appears; a folder is no project either.
    TextFile::requireRegularFile(QFile::encodeName(path).toStdString());
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        throw ParseError(stdPath, 0, 0, "cannot open project: " + file.errorString().toStdString());
    const QByteArray bytes = file.readAll();
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        // Report where the JSON broke as line and column, like every other reader.
        const QByteArray before = bytes.left(parseError.offset);
        const int line = int(before.count('\n')) + 1;
        const int column = int(parseError.offset - (before.lastIndexOf('\n') + 1)) + 1;
        throw ParseError(stdPath, line, column, parseError.errorString().toStdString());
    }
    const QJsonObject root = document.object();
    if (root.value(QStringLiteral("format")).toString() != QStringLiteral("motioncuts-project"))
        throw ParseError(stdPath, 1, 1, "not a MotionCuts project (missing \"format\": \"motioncuts-project\")");
    if (root.value(QStringLiteral("version")).toInt() > FormatVersion)
        throw ParseError(stdPath, 1, 1, "project written by a newer MotionCuts (version "
                                             + std::to_string(root.value(QStringLiteral("version")).toInt()) + ")");
    ProjectFile project;
    project.clipPath = resolved(path, root.value(QStringLiteral("clip")).toString());
    if (project.clipPath.isEmpty())
        throw ParseError(stdPath, 0, 0, "the project names no clip");
    project.skeletonPath = resolved(path, root.value(QStringLiteral("asf")).toString());
    const QJsonObject p = root.value(QStringLiteral("params")).toObject();
    if (auto m = methodFromName(p.value(QStringLiteral("method")).toString().toStdString()))
        project.params.method = *m;
    if (auto f = featureSetFromName(p.value(QStringLiteral("feature_set")).toString().toStdString()))
        project.params.featureSet = *f;
    project.params.workingFps = p.value(QStringLiteral("working_fps")).toDouble(project.params.workingFps);
    project.params.sigmaFrames = p.value(QStringLiteral("sigma_frames")).toDouble(project.params.sigmaFrames);
    project.params.k = p.value(QStringLiteral("k")).toInt(project.params.k);
    project.params.autoSigma = p.value(QStringLiteral("auto_sigma")).toBool(project.params.autoSigma);
    project.params.autoK = p.value(QStringLiteral("auto_k")).toBool(project.params.autoK);
    project.params.minSegmentSeconds = p.value(QStringLiteral("min_segment_seconds")).toDouble(project.params.minSegmentSeconds);
    project.params.featureWindowSeconds =
        p.value(QStringLiteral("feature_window_seconds")).toDouble(project.params.featureWindowSeconds);
    if (!(project.params.featureWindowSeconds > 0.0) || !std::isfinite(project.params.featureWindowSeconds))
        throw ParseError(stdPath, 0, 0, "params.feature_window_seconds must be a positive number of seconds");
    project.params.refineCuts = p.value(QStringLiteral("refine_cuts")).toBool(project.params.refineCuts);
    for (const QJsonValue& v : root.value(QStringLiteral("cuts")).toArray())
        project.cuts.cuts.push_back(v.toInt());
    for (const QJsonValue& v : root.value(QStringLiteral("labels")).toArray())
        project.cuts.labels.push_back(v.toInt());
    for (const QJsonValue& v : root.value(QStringLiteral("names")).toArray())
        project.cuts.names.append(v.toString());
    project.handEdited = root.value(QStringLiteral("hand_edited")).toBool();
    project.groundTruthPath = resolved(path, root.value(QStringLiteral("ground_truth")).toString());
    project.toleranceSeconds = root.value(QStringLiteral("tolerance_seconds")).toDouble(1.0);
    return project;
}

} // namespace motioncuts
