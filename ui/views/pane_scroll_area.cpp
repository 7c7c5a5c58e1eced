// SPDX-License-Identifier: MIT
#include "ui/views/pane_scroll_area.h"

#include <QScrollBar>

#include <algorithm>

namespace motioncuts {

PaneScrollArea::PaneScrollArea(QWidget* pane, QWidget* parent)
    : QScrollArea(parent)
{
    setWidget(pane);
    setWidgetResizable(true);
    setFrameShape(QFrame::NoFrame);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

QSize PaneScrollArea::minimumSizeHint() const
{
    // The pane's own width plus room for the vertical scroll bar; a few rows of height.
    const int width = widget()->minimumSizeHint().width() + verticalScrollBar()->sizeHint().width();
    return {width, std::min(widget()->minimumSizeHint().height(), 90)};
}

} // namespace motioncuts
