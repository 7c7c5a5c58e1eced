// SPDX-License-Identifier: MIT
#include "ui/session/autosave_timer.h"

#include "ui/session/project_file.h"
#include "ui/session/recovery_store.h"

#include <exception>
#include <stdexcept>

namespace motioncuts {

AutosaveTimer::AutosaveTimer(RecoveryStore& store, std::function<ProjectFile()> snapshot, QObject* parent)
    : QObject(parent)
    , m_store(store)
    , m_snapshot(std::move(snapshot))
{
    if (!m_snapshot)
        throw std::invalid_argument("AutosaveTimer: no snapshot function");
    m_timer.setSingleShot(true);
    m_timer.setInterval(DefaultInterval);
    connect(&m_timer, &QTimer::timeout, this, &AutosaveTimer::flushNow);
}

void AutosaveTimer::setInterval(std::chrono::milliseconds interval) { m_timer.setInterval(interval); }

void AutosaveTimer::markChanged()
{
    m_pending = true;
    m_lastChange = QDateTime::currentDateTime();
    // Never restarted while running: restarting on every change would let a steady stream
    // of edits (a drag) postpone the write forever.
    if (!m_timer.isActive())
        m_timer.start();
}

bool AutosaveTimer::flushNow()
{
    m_timer.stop();
    if (!m_pending)
        return true;
    try {
        m_store.save(m_snapshot(), m_title, m_documentPath, m_lastChange);
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
        m_timer.start(); // try again: the disk may have room by then
        return false;
    }
    m_pending = false;
    m_lastError.clear();
    emit recoverySaved(m_store.projectPath());
    return true;
}

bool AutosaveTimer::discardRecovery()
{
    m_timer.stop();
    m_pending = false;
    try {
        m_store.discard();
    } catch (const std::exception& e) {
        fail(QString::fromStdString(e.what()));
        return false;
    }
    m_lastError.clear();
    return true;
}

void AutosaveTimer::fail(const QString& message)
{
    const bool repeated = message == m_lastError;
    m_lastError = message;
    if (!repeated)
        emit recoveryFailed(message);
}

} // namespace motioncuts
