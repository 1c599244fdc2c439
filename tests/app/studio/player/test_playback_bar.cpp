// The playback bar: single steps ask for the neighbouring step and pause; Play asks the player
// (which may rewind) and the clock ticks at the chosen speed until Pause; a hold keeps Pause.
#include <QSignalSpy>
#include <QSlider>
#include <QToolButton>
#include <QtTest>

#include "app/studio/player/playback_bar.h"

using samuel::app::PlaybackBar;

class TestPlaybackBar : public QObject {
    Q_OBJECT
private slots:
    void stepsTimelineAndClock() {
        PlaybackBar bar;
        bar.setLength(40);
        bar.setPosition(10);
        QSignalSpy steps(&bar, &PlaybackBar::stepRequested);
        QSignalSpy ticks(&bar, &PlaybackBar::ticked);
        QSignalSpy plays(&bar, &PlaybackBar::playRequested);
        QToolButton* play = nullptr;
        QToolButton* back = nullptr;
        QToolButton* fwd = nullptr;
        for (auto* b : bar.findChildren<QToolButton*>()) {
            if (b->text() == "Play") play = b;
            if (b->text().contains("◀")) back = b;
            if (b->text().contains("▶")) fwd = b;
        }
        QVERIFY(play && back && fwd);
        fwd->click();
        back->click();
        QCOMPARE(steps.size(), 2);
        QCOMPARE(steps[0][0].toInt(), 11);
        QCOMPARE(steps[1][0].toInt(), 9);
        // setPosition is the player's echo, not a request.
        bar.setPosition(20);
        QCOMPARE(steps.size(), 2);
        // The timeline dragged by the user is a request.
        bar.findChild<QSlider*>()->setValue(30);
        QCOMPARE(steps.size(), 3);
        QCOMPARE(steps[2][0].toInt(), 30);

        play->click();
        QCOMPARE(plays.size(), 1);
        QVERIFY(!bar.running());  // the player decides; it calls play()
        bar.play();
        QVERIFY(bar.running());
        QCOMPARE(play->text(), QString("Pause"));
        QVERIFY(ticks.wait(2000));  // the clock ticks at the default 10 per second
        bar.hold();
        QVERIFY(!bar.running());
        QCOMPARE(play->text(), QString("Pause"));
        bar.pause();
        QCOMPARE(play->text(), QString("Play"));
        // A single step while playing pauses.
        bar.play();
        fwd->click();
        QVERIFY(!bar.running());
        QCOMPARE(play->text(), QString("Play"));
    }
};

QTEST_MAIN(TestPlaybackBar)
#include "test_playback_bar.moc"
