// The playback bar: play / pause, single steps, timeline, speed and the playback clock.
#include "app/studio/player/playback_bar.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QTimer>
#include <QToolButton>

namespace samuel::app {

namespace {
// Playback rates in decisions per second; the last is "as fast as it draws".
constexpr int kRates[] = {1, 2, 5, 10, 20, 50, 0};
constexpr int kRateCount = int(sizeof kRates / sizeof kRates[0]);
}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
    playButton_ = new QToolButton;
    playButton_->setText("Play");
    playButton_->setCheckable(true);
    auto* back = new QToolButton;
    back->setText("◀ Step");
    auto* fwd = new QToolButton;
    fwd->setText("Step ▶");
    timeline_ = new QSlider(Qt::Horizontal);
    timeline_->setRange(0, 0);
    speed_ = new QSlider(Qt::Horizontal);
    speed_->setRange(0, kRateCount - 1);
    speed_->setValue(3);
    speed_->setFixedWidth(110);
    speedLabel_ = new QLabel;
    speedLabel_->setMinimumWidth(70);

    auto* controls = new QHBoxLayout(this);
    controls->setContentsMargins(0, 0, 0, 0);
    controls->addWidget(playButton_);
    controls->addWidget(back);
    controls->addWidget(fwd);
    controls->addWidget(timeline_, 1);
    controls->addWidget(new QLabel("Speed"));
    controls->addWidget(speed_);
    controls->addWidget(speedLabel_);

    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &PlaybackBar::ticked);
    connect(playButton_, &QToolButton::toggled, this,
            [this](bool on) { on ? emit playRequested() : pause(); });
    connect(back, &QToolButton::clicked, this, [this] {
        pause();
        emit stepRequested(timeline_->value() - 1);
    });
    connect(fwd, &QToolButton::clicked, this, [this] {
        pause();
        emit stepRequested(timeline_->value() + 1);
    });
    connect(timeline_, &QSlider::valueChanged, this, &PlaybackBar::stepRequested);
    connect(speed_, &QSlider::valueChanged, this, &PlaybackBar::updateSpeed);
    updateSpeed();
}

void PlaybackBar::setLength(int steps) {
    QSignalBlocker block(timeline_);
    timeline_->setRange(0, steps);
}

void PlaybackBar::setPosition(int k) {
    QSignalBlocker block(timeline_);
    timeline_->setValue(k);
}

void PlaybackBar::play() {
    {
        QSignalBlocker block(playButton_);
        playButton_->setChecked(true);
    }
    playButton_->setText("Pause");
    updateSpeed();
    timer_->start();
}

void PlaybackBar::pause() {
    timer_->stop();
    QSignalBlocker block(playButton_);
    playButton_->setChecked(false);
    playButton_->setText("Play");
}

void PlaybackBar::hold() {
    timer_->stop();
}

bool PlaybackBar::running() const {
    return timer_->isActive();
}

void PlaybackBar::updateSpeed() {
    const int rate = kRates[speed_->value()];
    timer_->setInterval(rate == 0 ? 0 : 1000 / rate);
    speedLabel_->setText(rate == 0 ? "max" : rate == 1 ? "real time" : QString("%1×").arg(rate));
}

}  // namespace samuel::app
