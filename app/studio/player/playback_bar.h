#pragma once
/// The room view's playback controls: play / pause, single steps, a timeline over the
/// episode's decisions and a speed slider; it owns the playback clock.

#include <QWidget>

class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace samuel::app {

/// Play / pause, step back and forward, timeline and speed, for an episode of some length.
class PlaybackBar : public QWidget {
    Q_OBJECT
public:
    explicit PlaybackBar(QWidget* parent = nullptr);

    /// Decisions in the episode: the timeline runs from 0 (the start) to `steps` (the end).
    void setLength(int steps);
    /// Moves the timeline to step k without emitting stepRequested.
    void setPosition(int k);
    /// Starts the clock (ticks at the chosen speed) and shows Pause.
    void play();
    /// Stops the clock and shows Play.
    void pause();
    /// Stops the clock but keeps showing Pause (a hold, as between loops of an auto-played
    /// episode); play() goes on.
    void hold();
    /// True while the clock runs.
    bool running() const;

signals:
    /// The user asked for step k: the timeline moved, or a single step (playback paused).
    void stepRequested(int k);
    /// The clock ticked: show the next step.
    void ticked();
    /// Play was pressed while paused (the player may rewind first).
    void playRequested();

private:
    void updateSpeed();
    QToolButton* playButton_;
    QSlider* timeline_;
    QSlider* speed_;
    QLabel* speedLabel_;
    QTimer* timer_;
};

}  // namespace samuel::app
