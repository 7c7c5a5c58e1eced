// SPDX-License-Identifier: MIT
#include "ui/views/playback_controller.h"

#include <algorithm>
#include <cmath>

namespace motioncuts {

PlaybackController::PlaybackController(QObject* parent)
    : QObject(parent)
{
    // The timer only asks for repaints; which frame to show comes from the clock.
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(8);
    connect(&m_timer, &QTimer::timeout, this, &PlaybackController::tick);
}

void PlaybackController::setClip(int firstFrame, int lastFrame, double fps)
{
    pause();
    m_firstFrame = firstFrame;
    m_lastFrame = std::max(firstFrame, lastFrame);
    m_fps = fps > 0 ? fps : 120.0;
    m_looping = false;
    setFrame(firstFrame);
}

void PlaybackController::setSpeed(double speed)
{
    speed = std::clamp(speed, MinSpeed, MaxSpeed);
    if (speed == m_speed)
        return;
    restartClock(); // keep the current frame, continue at the new rate
    m_speed = speed;
    emit speedChanged(speed);
}

void PlaybackController::setLoopRange(int first, int last)
{
    m_loopFirst = std::clamp(first, m_firstFrame, m_lastFrame);
    m_loopLast = std::clamp(last, m_loopFirst, m_lastFrame);
    m_looping = true;
    if (m_frame < m_loopFirst || m_frame > m_loopLast)
        seek(m_loopFirst);
}

void PlaybackController::clearLoopRange()
{
    m_looping = false;
}

void PlaybackController::play()
{
    if (m_playing)
        return;
    if (m_frame >= rangeLast())
        setFrame(rangeFirst()); // play from the start after reaching the end
    m_playing = true;
    restartClock();
    m_timer.start();
    emit playingChanged(true);
}

void PlaybackController::pause()
{
    if (!m_playing)
        return;
    m_playing = false;
    m_timer.stop();
    emit playingChanged(false);
}

void PlaybackController::togglePlay()
{
    m_playing ? pause() : play();
}

void PlaybackController::seek(int frame)
{
    setFrame(std::clamp(frame, m_firstFrame, m_lastFrame));
    restartClock();
}

void PlaybackController::step(int frames)
{
    pause();
    seek(m_frame + frames);
}

void PlaybackController::restartClock()
{
    m_startFrame = m_frame;
    m_clock.start();
}

void PlaybackController::tick()
{
    const double elapsedSeconds = double(m_clock.nsecsElapsed()) * 1e-9;
    const int advanced = int(std::floor(elapsedSeconds * m_fps * m_speed));
    int frame = m_startFrame + advanced;
    const int first = rangeFirst();
    const int last = rangeLast();
    if (frame > last) {
        if (m_looping) {
            const int length = last - first + 1;
            frame = first + (frame - first) % length;
            // Re-anchor so the modulo stays small and exact over long loops.
            m_startFrame = frame;
            m_clock.start();
        } else {
            setFrame(last);
            pause();
            return;
        }
    }
    setFrame(frame);
}

void PlaybackController::setFrame(int frame)
{
    if (frame == m_frame)
        return;
    m_frame = frame;
    emit frameChanged(frame);
}

} // namespace motioncuts
