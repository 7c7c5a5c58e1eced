// SPDX-License-Identifier: MIT
#include "ui/views/cut_handle_drag.h"

#include <QApplication>

#include <cmath>

namespace motioncuts {

CutHandleDrag::CutHandleDrag(QObject* parent)
    : QObject(parent)
{
}

void CutHandleDrag::press(int cutIndex, int frame, double x)
{
    m_cut = cutIndex;
    m_origin = m_frame = frame;
    m_pressX = x;
    m_moved = false;
}

bool CutHandleDrag::moveTo(int frame, double x)
{
    if (m_cut < 0)
        return false;
    if (!m_moved) {
        // A shaky click is not a drag.
        if (std::abs(x - m_pressX) < QApplication::startDragDistance())
            return false;
        m_moved = true;
        emit cutDragStarted(m_cut);
    }
    if (frame == m_frame)
        return false;
    m_frame = frame;
    emit cutDragMoved(m_cut, frame);
    return true;
}

void CutHandleDrag::release()
{
    if (m_cut < 0)
        return;
    const int cut = m_cut;
    m_cut = -1;
    if (m_moved)
        emit cutDragFinished(cut, m_origin, m_frame);
    else
        emit cutClicked(cut);
}

bool CutHandleDrag::cancel()
{
    if (m_cut < 0)
        return false;
    const int cut = m_cut;
    m_cut = -1;
    if (m_moved && m_frame != m_origin)
        emit cutDragMoved(cut, m_origin);
    if (m_moved)
        emit cutDragFinished(cut, m_origin, m_origin);
    m_frame = m_origin;
    return true;
}

void CutHandleDrag::abandon()
{
    m_cut = -1;
    m_moved = false;
}

} // namespace motioncuts
