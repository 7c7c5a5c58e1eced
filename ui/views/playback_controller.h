// SPDX-License-Identifier: MIT
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

namespace motioncuts {

/// Plays a clip at its real capture rate (120 fps clips included) times a speed factor.
///
/// The frame shown is derived from wall time (QElapsedTimer) since play started, not by
/// counting timer ticks, so a slow repaint drops frames instead of slowing playback.
/// Frames are source frame numbers.
class PlaybackController : public QObject {
    Q_OBJECT
public:
    explicit PlaybackController(QObject* parent = nullptr);

    /// Sets the clip: source frame range (inclusive) and capture rate in frames per second.
    void setClip(int firstFrame, int lastFrame, double fps);
    int firstFrame() const { return m_firstFrame; }
    int lastFrame() const { return m_lastFrame; }
    double fps() const { return m_fps; }
    int frame() const { return m_frame; }
    bool isPlaying() const { return m_playing; }

    static constexpr double MinSpeed = 0.25;
    static constexpr double MaxSpeed = 4.0;
    double speed() const { return m_speed; }
    /// Clamped to [MinSpeed, MaxSpeed].
    void setSpeed(double speed);

    /// Loops [first, last] instead of the whole clip while set (e.g. the current segment).
    void setLoopRange(int first, int last);
    void clearLoopRange();
    bool isLooping() const { return m_looping; }

public slots:
    void play();
    void pause();
    void togglePlay();
    /// Jumps to `frame` (clamped); keeps playing from there if playing.
    void seek(int frame);
    void step(int frames);

signals:
    void frameChanged(int frame);
    void playingChanged(bool playing);
    void speedChanged(double speed);

private:
    void tick();
    void restartClock();
    int rangeFirst() const { return m_looping ? m_loopFirst : m_firstFrame; }
    int rangeLast() const { return m_looping ? m_loopLast : m_lastFrame; }
    void setFrame(int frame);

    QTimer m_timer;
    QElapsedTimer m_clock;
    int m_firstFrame = 1;
    int m_lastFrame = 1;
    double m_fps = 120.0;
    double m_speed = 1.0;
    int m_frame = 1;
    int m_startFrame = 1; ///< frame at the moment m_clock was (re)started
    bool m_playing = false;
    bool m_looping = false;
    int m_loopFirst = 1;
    int m_loopLast = 1;
};

} // namespace motioncuts
