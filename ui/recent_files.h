// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace motioncuts {

/// Most recently opened clips and projects, kept in QSettings and shown in a menu.
class RecentFiles : public QObject {
    Q_OBJECT
public:
    static constexpr int MaxEntries = 10;

    /// `menu` is filled and kept up to date; not owned.
    explicit RecentFiles(QMenu* menu, QObject* parent = nullptr);

    QStringList files() const { return m_files; }
    void add(const QString& path);
    void remove(const QString& path);
    void clear();

signals:
    void openRequested(const QString& path);

private:
    void save();
    void rebuildMenu();

    QMenu* m_menu;
    QStringList m_files;
};

} // namespace motioncuts
