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
        // Once a trial is over the wheels do not move.
        const double x = r.odometry().pose.x;
        r.command({5, 0});
        r.advance(1);
        QCOMPARE(r.odometry().pose.x, x);
    }
};

QTEST_APPLESS_MAIN(TestStandIn)
#include "test_stand_in.moc"
