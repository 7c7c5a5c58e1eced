// SPDX-License-Identifier: MIT
#include "ui/data_paths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace motioncuts {

QString DataPaths::demoDataDir()
{
    QStringList candidates;
    if (QCoreApplication::instance()) {
        const QDir app(QCoreApplication::applicationDirPath());
        for (const char* relative : {"data", "../data", "../share/motioncuts/data", "../../data", "../../../data"})
            candidates << app.absoluteFilePath(QString::fromLatin1(relative));
    }
#ifdef MOTIONCUTS_SOURCE_DATA_DIR
    candidates << QStringLiteral(MOTIONCUTS_SOURCE_DATA_DIR);
#endif
    for (const QString& dir : candidates)
        if (QFileInfo::exists(QDir(dir).absoluteFilePath(QStringLiteral("demo.amc"))))
            return QDir::cleanPath(dir);
    return {};
}

QString DataPaths::demoClip()
{
    const QString dir = demoDataDir();
    return dir.isEmpty() ? QString() : QDir(dir).absoluteFilePath(QStringLiteral("demo.amc"));
}

QString DataPaths::demoGroundTruth()
{
    const QString dir = demoDataDir();
    const QString path = QDir(dir).absoluteFilePath(QStringLiteral("demo_groundtruth.csv"));
    return !dir.isEmpty() && QFileInfo::exists(path) ? path : QString();
}

} // namespace motioncuts
