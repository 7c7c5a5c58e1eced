// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QPointer>

class QAbstractSpinBox;
class QWidget;

namespace motioncuts {

/// Gives the keyboard back to the editor after a value was typed into a spin box, so Space
/// plays and the arrow keys step again instead of moving the text cursor: Enter commits the
/// value, Escape puts back the value the box had, and both move the focus to `home` (the
/// timeline). A click on the background of a watched area takes the focus there too.
class SpinBoxFocusGuard : public QObject {
    Q_OBJECT
public:
    /// `home` is not owned; when it is gone or hidden the focus is simply cleared.
    explicit SpinBoxFocusGuard(QWidget* home, QObject* parent = nullptr);

    /// Guards every spin box inside `area` (existing ones) and lets a click on the area's
    /// own background take the focus away from them.
    void watch(QWidget* area);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void giveBack(QAbstractSpinBox* box);

    QPointer<QWidget> m_home;
};

} // namespace motioncuts
