// SPDX-License-Identifier: MIT
#include "ui/views/spin_box_focus_guard.h"

#include <QDoubleSpinBox>
#include <QKeyEvent>
#include <QSpinBox>
#include <QWidget>

namespace motioncuts {

SpinBoxFocusGuard::SpinBoxFocusGuard(QWidget* home, QObject* parent)
    : QObject(parent)
    , m_home(home)
{
}

void SpinBoxFocusGuard::watch(QWidget* area)
{
    // Clicks on labels and empty space land on the nearest ancestor that takes click focus.
    if (area->focusPolicy() == Qt::NoFocus)
        area->setFocusPolicy(Qt::ClickFocus);
    for (QAbstractSpinBox* box : area->findChildren<QAbstractSpinBox*>())
        box->installEventFilter(this);
}

bool SpinBoxFocusGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() != QEvent::KeyPress)
        return false;
    auto* box = qobject_cast<QAbstractSpinBox*>(watched);
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (!box)
        return false;
    if (key == Qt::Key_Return || key == Qt::Key_Enter) {
        box->interpretText(); // commits what was typed (the boxes do not track keystrokes)
        giveBack(box);
        return true;
    }
    if (key == Qt::Key_Escape) {
        // Setting the value it already has rewrites the text: what was typed is dropped.
        if (auto* whole = qobject_cast<QSpinBox*>(box))
            whole->setValue(whole->value());
        else if (auto* real = qobject_cast<QDoubleSpinBox*>(box))
            real->setValue(real->value());
        giveBack(box);
        return true;
    }
    return false;
}

void SpinBoxFocusGuard::giveBack(QAbstractSpinBox* box)
{
    if (m_home && m_home->isVisible() && m_home->isEnabled())
        m_home->setFocus(Qt::OtherFocusReason);
    else
        box->clearFocus();
}

} // namespace motioncuts
