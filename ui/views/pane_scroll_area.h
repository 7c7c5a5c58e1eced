// SPDX-License-Identifier: MIT
#pragma once

#include <QScrollArea>

namespace motioncuts {

/// Holds a side pane (parameters, ground truth) so that on a small screen it scrolls
/// vertically instead of setting the window's minimum height; it never scrolls sideways, so
/// it is as narrow as the pane allows and no narrower.
class PaneScrollArea : public QScrollArea {
    Q_OBJECT
public:
    /// Takes ownership of `pane`.
    explicit PaneScrollArea(QWidget* pane, QWidget* parent = nullptr);

    QSize minimumSizeHint() const override;
};

} // namespace motioncuts
