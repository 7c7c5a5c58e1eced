// SPDX-License-Identifier: MIT
#pragma once

// Direct mouse events: deterministic on every platform (QTest::mouseMove may warp the
// cursor instead of sending an event).

#include <QApplication>
#include <QMouseEvent>
#include <QWidget>

namespace motioncuts::test {

inline void sendMouse(QWidget* w, QEvent::Type type, QPointF pos, Qt::MouseButton button, Qt::MouseButtons buttons)
{
    QMouseEvent event(type, pos, w->mapToGlobal(pos), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(w, &event);
}
inline void press(QWidget* w, QPointF pos, Qt::MouseButton b = Qt::LeftButton) { sendMouse(w, QEvent::MouseButtonPress, pos, b, b); }
inline void move(QWidget* w, QPointF pos, Qt::MouseButtons held = Qt::LeftButton) { sendMouse(w, QEvent::MouseMove, pos, Qt::NoButton, held); }
inline void release(QWidget* w, QPointF pos, Qt::MouseButton b = Qt::LeftButton) { sendMouse(w, QEvent::MouseButtonRelease, pos, b, Qt::NoButton); }

} // namespace motioncuts::test
