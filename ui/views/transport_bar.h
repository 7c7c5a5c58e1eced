// SPDX-License-Identifier: MIT
#pragma once

#include <QWidget>

class QComboBox;
class QLabel;

namespace motioncuts {

class EditorActions;

/// The playback controls under the skeleton: previous cut, step, play, step, next cut, loop
/// (buttons of the window's actions), the speed and the frame counter.
class TransportBar : public QWidget {
    Q_OBJECT
public:
    explicit TransportBar(const EditorActions& actions, QWidget* parent = nullptr);

    /// Speeds relative to the capture rate, slowest first.
    QComboBox* speedBox() const { return m_speed; }
    double speed() const;
    void faster();
    void slower();
    /// "frame 123 / 4000   0:01.02".
    void showFrame(int frame, int firstFrame, int lastFrame, double fps);
    QString frameText() const;

signals:
    void speedChanged(double speed);

private:
    QComboBox* m_speed = nullptr;
    QLabel* m_frame = nullptr;
};

} // namespace motioncuts
