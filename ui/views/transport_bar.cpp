// SPDX-License-Identifier: MIT
#include "ui/views/transport_bar.h"

#include "ui/editor_actions.h"

#include <QAction>
#include <QComboBox>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QStyle>
#include <QToolButton>

#include <algorithm>

namespace motioncuts {

TransportBar::TransportBar(const EditorActions& actions, QWidget* parent)
    : QWidget(parent)
{
    setAutoFillBackground(true);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 4, 8, 0);
    auto button = [this, layout](QAction* action, QStyle::StandardPixmap icon) {
        auto* b = new QToolButton;
        if (icon != QStyle::SP_CustomBase)
            action->setIcon(style()->standardIcon(icon));
        b->setDefaultAction(action);
        b->setToolButtonStyle(icon != QStyle::SP_CustomBase ? Qt::ToolButtonIconOnly : Qt::ToolButtonTextOnly);
        b->setAutoRaise(true);
        b->setMinimumWidth(32);
        layout->addWidget(b);
    };
    button(actions.previousCut, QStyle::SP_MediaSkipBackward);
    button(actions.stepBack, QStyle::SP_MediaSeekBackward);
    button(actions.play, QStyle::SP_MediaPlay);
    button(actions.stepForward, QStyle::SP_MediaSeekForward);
    button(actions.nextCut, QStyle::SP_MediaSkipForward);
    button(actions.loop, QStyle::SP_CustomBase);
    layout->addSpacing(8);
    // No "Speed:" label: the "1×" says what it is, and the bar must fit beside 1024-pixel-wide
    // side panes with the frame counter in full.
    m_speed = new QComboBox;
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0})
        m_speed->addItem(QStringLiteral("%1×").arg(s), s);
    m_speed->setCurrentIndex(2);
    m_speed->setToolTip(tr("Playback speed relative to the clip's capture rate"));
    m_speed->setAccessibleName(tr("Playback speed"));
    layout->addWidget(m_speed);
    layout->addStretch(1);
    m_frame = new QLabel;
    m_frame->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_frame->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    layout->addWidget(m_frame);
    connect(m_speed, &QComboBox::currentIndexChanged, this, [this] { emit speedChanged(speed()); });
}

double TransportBar::speed() const
{
    return m_speed->currentData().toDouble();
}

void TransportBar::faster()
{
    m_speed->setCurrentIndex(std::min(m_speed->count() - 1, m_speed->currentIndex() + 1));
}

void TransportBar::slower()
{
    m_speed->setCurrentIndex(std::max(0, m_speed->currentIndex() - 1));
}

void TransportBar::showFrame(int frame, int firstFrame, int lastFrame, double fps)
{
    const double seconds = (frame - firstFrame) / fps;
    const int minutes = int(seconds / 60.0);
    m_frame->setText(tr("frame %1 / %2   %3")
                         .arg(frame, 5)
                         .arg(lastFrame)
                         .arg(QStringLiteral("%1:%2").arg(minutes).arg(seconds - minutes * 60.0, 5, 'f', 2, QLatin1Char('0'))));
}

QString TransportBar::frameText() const
{
    return m_frame->text();
}

} // namespace motioncuts
