// The robot stand-in: commands are clamped, the watchdog stops the wheels, the e-stop latches,
// and trials end as episodes do.
#include <QtTest>

#include <cmath>

#include "core/robot/stand_in.h"

using namespace samuel::core;
using namespace samuel::core::robot;

namespace {
Profile paper() {
    return loadProfile("paper");
}
}  // namespace

class TestStandIn : public QObject {
    Q_OBJECT
private slots:
    void drivesClampsAndStopsByTheWatchdog() {
        const Task task;
        const Profile p = paper();
        StandIn r(task, p, 1);
        r.startTrial(12345);
        QVERIFY(r.status().running);
        r.command({50, 0});  // far above the limit
        QCOMPARE(r.applied().speed, task.maxSpeed);
        const double x0 = r.odometry().pose.x;
        // Commands every 0.25 s for 4 s: 4 s at 5 in/s.
        for (int k = 0; k < 16; ++k) {
            r.command({50, 0});
            r.advance(0.25);
        }
        const double x1 = r.odometry().pose.x;
        QVERIFY2(std::fabs(x1 - x0 - 20) < 0.5, qPrintable(QString::number(x1 - x0)));
        // No more commands: it rolls for at most the watchdog's 0.5 s, then stands.
        r.advance(2.0);
        const double x2 = r.odometry().pose.x;
        QVERIFY2(x2 - x1 <= 0.5 * task.maxSpeed + 0.3, qPrintable(QString::number(x2 - x1)));
        QCOMPARE(r.applied().speed, 0.0);
        r.advance(2.0);
        QCOMPARE(r.odometry().pose.x, x2);
        // A non-finite command is ignored.
        r.command({NAN, 10});
        QCOMPARE(r.applied().speed, 0.0);
    }

    void estopLatchesUntilCleared() {
        const Task task;
        const Profile p = paper();
        StandIn r(task, p, 1);
        r.startTrial(12345);
        r.command({5, 0});
        r.engageEstop();
        QCOMPARE(r.applied().speed, 0.0);
        const double x = r.odometry().pose.x;
        for (int k = 0; k < 8; ++k) {
            r.command({5, 0});
            r.advance(0.25);
        }
        QCOMPARE(r.odometry().pose.x, x);
        r.clearEstop();
        r.command({5, 0});
        r.advance(0.25);
        QVERIFY(r.odometry().pose.x > x);
    }

    void trialsEndLikeEpisodes() {
        Task task;
        const Profile p = paper();
        StandIn r(task, p, 1);
        // An empty straight run: success after about (216 - 18) / 5 s.
        r.startTrial(12345);
        double t = 0;
        while (r.status().running && t < 100) {
            r.command({5, 0});
            r.advance(0.2);
            t += 0.2;
        }
        const TrialStatus s = r.status();
        QVERIFY(!s.running);
        QVERIFY(s.outcome == Outcome::Success || s.outcome == Outcome::Collision);
        // Standing still: a timeout after the task's 80 s.
        r.startTrial(12345);
        r.advance(81);
        QCOMPARE(r.status().outcome, Outcome::Timeout);
        QVERIFY(std::fabs(r.status().elapsed - 80) < 1e-6);
        QCOMPARE(r.status().steps, task.maxSteps);
    }

    // A timeout lasts exactly the task's decision periods, whatever the caller's time steps
    // (the server's tick is 0.4 s at --time-scale 20: 0.4 does not divide 80 in binary).
    void timeoutIsExactlyTheTasksSteps() {
        const Task task;
        for (double dt : {0.4, 0.3, 0.7, 1.0}) {
            StandIn r(task, paper(), 1);
            r.startTrial(12345);
            int ticks = 0;
            while (r.status().running && ticks < 1000) {
                QVERIFY(r.status().steps <= task.maxSteps);
                r.advance(dt);
                ++ticks;
            }
            QCOMPARE(r.status().outcome, Outcome::Timeout);
            QCOMPARE(r.status().elapsed, double(task.maxSteps) * task.decisionPeriod);
            QCOMPARE(r.status().steps, task.maxSteps);
        }
        // Steps count begun periods while running, as an episode's steps do.
        StandIn r(task, paper(), 1);
        r.startTrial(12345);
        QCOMPARE(r.status().steps, 1);
        r.advance(1.0);
        QCOMPARE(r.status().steps, 2);
        r.advance(0.5);
        QCOMPARE(r.status().steps, 2);
    }

    // Once a trial is over the wheels hold still while the deploying host's commands still
    // arrive; after a pause of the watchdog's time, /cmd_vel drives the base again.
    void heldAfterATrialThenFreeDrive() {
        const Task task;
        StandIn r(task, paper(), 1);
        r.startTrial(12345);
        for (int k = 0; k < 85 * 5 && r.status().running; ++k) {
            r.command({0, 0});
            r.advance(0.2);
        }
        QCOMPARE(r.status().outcome, Outcome::Timeout);
        const double x = r.odometry().pose.x;
        for (int k = 0; k < 10; ++k) {
            r.command({5, 0});  // the host's repeats, until it hears the trial ended
            r.advance(0.1);
        }
        QCOMPARE(r.odometry().pose.x, x);
        r.advance(1.0);  // commands pause
        r.command({5, 0});
        r.advance(0.4);
        QVERIFY(r.odometry().pose.x > x + 1);
        QVERIFY(!r.status().running);
        QCOMPARE(r.status().outcome, Outcome::Timeout);
    }

    // Before any trial the base drives on the free-drive layout, watchdog and e-stop as ever;
    // a contact is a bumper stop, not an outcome.
    void freeDriveOutsideTrials() {
        const Task task;
        StandIn r(task, paper(), 1);
        r.startFreeDrive(7);
        QVERIFY(!r.status().running);
        const double x0 = r.odometry().pose.x;
        for (int k = 0; k < 8; ++k) {
            r.command({5, 0});
            r.advance(0.25);
        }
        const double x1 = r.odometry().pose.x;
        QVERIFY2(std::fabs(x1 - x0 - 10) < 0.5, qPrintable(QString::number(x1 - x0)));
        QCOMPARE(r.odometry().speed, 5.0);
        r.advance(2.0);  // the watchdog
        QCOMPARE(r.applied().speed, 0.0);
        QVERIFY(r.odometry().pose.x - x1 <= 0.5 * 5 + 0.3);
        r.engageEstop();
        const double x2 = r.odometry().pose.x;
        r.command({5, 0});
        r.advance(1.0);
        QCOMPARE(r.odometry().pose.x, x2);
        r.clearEstop();
        // Straight on until something is touched: the wheels stop, the trial state stays idle.
        for (int k = 0; k < 100 * 4 && r.sense().tactile == 0; ++k) {
            r.command({5, 0});
            r.advance(0.25);
        }
        QVERIFY(!r.status().running);
        if (r.sense().tactile != 0) QCOMPARE(r.applied().speed, 0.0);
    }
};

QTEST_APPLESS_MAIN(TestStandIn)
#include "test_stand_in.moc"
