// Drive kinematics, every payoff case, and bit-for-bit determinism of traces.
#include <QtTest>

#include <cmath>

#include "core/random.h"
#include "core/sim/episode.h"
#include "core/sim/layout.h"
#include "core/sim/profile.h"
#include "core/sim/units.h"
#include "core/sim/world.h"

using namespace samuel::core;

namespace {
// Plays a fixed action forever.
class Constant : public Controller {
public:
    explicit Constant(Action a) : a_(a) {}
    Decision decide(const SensorState&, const Action&) override {
        return {a_, -1, -1, MatchKind::None};
    }

private:
    Action a_;
};
}  // namespace

class TestEpisode : public QObject {
    Q_OBJECT
private slots:
    void straightDriveMovesFiftyInches() {
        const Task task;
        const Profile paper = loadProfile("paper");
        RobotWorld w(task, Layout{}, paper);
        for (int s = 0; s < 10; ++s) QCOMPARE(w.drive(5, 0, 1.0).segments, 0u);
        QVERIFY2(std::fabs(w.pose().x - (task.startX + 50)) < 0.05,
                 qPrintable(QString::number(w.pose().x)));
        QVERIFY(std::fabs(w.pose().y - task.startY) < 1e-3);
    }

    // In open floor the world skips Box2D and integrates as Box2D would; the poses, contacts
    // and forces must be the engine's own, bit for bit, in both profiles, on layouts where
    // the robot wanders among the boxes and into them.
    void openFloorIsTheEnginesOwnMotion() {
        const Task task;
        for (const char* name : {"paper", "reality"}) {
            const Profile profile = loadProfile(name);
            long open = 0, engine = 0, contacts = 0;
            for (std::uint64_t seed = 1; seed <= 150; ++seed) {
                const Layout layout = generateLayout(task, seed);
                RobotWorld fast(task, layout, profile), exact(task, layout, profile);
                exact.setOpenFloorShortcut(false);
                Rng rng(seed);
                for (int step = 0; step < 80; ++step) {
                    const double speed = rng.chance(0.2) ? 0.0 : rng.uniform(-1, 5);
                    const double turn = rng.chance(0.3) ? 0.0 : rng.uniform(-40, 40);
                    const double part = rng.chance(0.5) ? 1.0 : 0.25;  // a link delay's split
                    const Contact a = fast.drive(speed, turn, part);
                    const Contact b = exact.drive(speed, turn, part);
                    QCOMPARE(fast.pose(), exact.pose());
                    QCOMPARE(a.segments, b.segments);
                    QCOMPARE(a.touched, b.touched);
                    QVERIFY(a.peakForce == b.peakForce);  // exact, not QCOMPARE's fuzzy doubles
                    if (a.touched) ++contacts;
                    if (a.segments) break;
                }
                open += fast.openSteps(), engine += fast.engineSteps();
                QCOMPARE(exact.openSteps(), 0L);
            }
            // Both paths were exercised: most sub-steps in open floor, some near boxes.
            QVERIFY2(open > 2 * engine && engine > 0 && contacts > 20,
                     qPrintable(QString("%1: %2 open, %3 engine sub-steps, %4 contacts")
                                    .arg(name)
                                    .arg(open)
                                    .arg(engine)
                                    .arg(contacts)));
        }
    }

    void turningFortyDegreesPerSecondForNineSeconds() {
        const Task task;
        const Profile paper = loadProfile("paper");
        RobotWorld w(task, Layout{}, paper);
        double total = 0, last = w.pose().theta;
        for (int s = 0; s < 9; ++s) {
            w.drive(0, 40, 1.0);
            total += units::wrapRad(w.pose().theta - last);
            last = w.pose().theta;
        }
        QVERIFY2(std::fabs(units::radToDeg(total) - 360) < 0.01,
                 qPrintable(QString::number(units::radToDeg(total))));
        QVERIFY(std::fabs(w.pose().x - task.startX) < 1e-3);
    }

    void actionsAreClampedToTheLimits() {
        const Task task;
        Constant fast({50, 400});
        Trace trace;
        runEpisode(task, loadProfile("paper"), Layout{}, fast, 1, 1, &trace);
        QCOMPARE(trace.steps[0].decision.action.speed, task.maxSpeed);
        QCOMPARE(trace.steps[0].decision.action.turn, task.maxTurn);
    }

    void payoffCases() {
        const Task task;
        QCOMPARE(payoff(task, Outcome::Success, 40, 0), 0.75);
        QCOMPARE(payoff(task, Outcome::Success, 80, 0), 0.5);
        QCOMPARE(payoff(task, Outcome::Collision, 12, 100), 0.0);
        const double d0 = task.goalX - task.startX;
        QCOMPARE(payoff(task, Outcome::Timeout, 80, d0 / 2), 0.2);
        QCOMPARE(payoff(task, Outcome::Timeout, 80, d0 * 2), 0.0);  // further than it started
    }

    void successCollisionAndTimeoutEpisodes() {
        Task task;
        task.goalRadius = 20;  // 196 in to go: no float rounding at a step boundary
        const Profile paper = loadProfile("paper");
        // An empty room: straight at the goal succeeds in ceil(196/5) = 40 steps.
        Constant straight({5, 0});
        const EpisodeResult ok = runEpisode(task, paper, Layout{}, straight, 1, 1);
        QCOMPARE(ok.outcome, Outcome::Success);
        QCOMPARE(ok.steps, 40);
        QCOMPARE(ok.payoff, 1 - 0.5 * 40 / 80.0);
        // A box in the way: collision, payoff 0.
        Layout blocked;
        blocked.boxes.push_back({120, 144, 30});
        const EpisodeResult hit = runEpisode(task, paper, blocked, straight, 1, 1);
        QCOMPARE(hit.outcome, Outcome::Collision);
        QCOMPARE(hit.payoff, 0.0);
        QCOMPARE(hit.steps, int(std::ceil((120 - 15 - task.robotRadius - task.startX) / 5.0)));
        // Standing still: timeout after 80 steps, no progress, payoff 0.
        Constant still({0, 0});
        const EpisodeResult idle = runEpisode(task, paper, Layout{}, still, 1, 1);
        QCOMPARE(idle.outcome, Outcome::Timeout);
        QCOMPARE(idle.steps, 80);
        QCOMPARE(idle.payoff, 0.0);
    }

    void sameSeedSameTraceBitForBit() {
        const Task task;
        for (const char* name : {"paper", "reality"}) {
            const Profile p = loadProfile(name);
            const Layout l = generateLayout(task, 99);
            HeadingController c1, c2, c3;
            Trace a, b, c;
            runEpisode(task, p, l, c1, 5, 5, &a);
            runEpisode(task, p, l, c2, 5, 5, &b);
            QVERIFY(a == b);
            QVERIFY(!a.steps.empty());
            const Layout other = generateLayout(task, 100);
            runEpisode(task, p, other, c3, 6, 6, &c);
            QVERIFY(!(a == c));
        }
    }

    void realityNoiseDependsOnSeed() {
        const Task task;
        const Profile p = loadProfile("reality");
        const Layout l = generateLayout(task, 7);
        HeadingController c1, c2;
        Trace a, b;
        runEpisode(task, p, l, c1, 1, 1, &a);
        runEpisode(task, p, l, c2, 2, 1, &b);
        QVERIFY(!(a.steps[0].raw == b.steps[0].raw) || !(a.finalPose == b.finalPose));
    }

    void odometryDriftsOnlyInReality() {
        const Task task;
        Constant straight({5, 10});
        Trace paper, real;
        runEpisode(task, loadProfile("paper"), Layout{}, straight, 3, 3, &paper);
        for (const auto& s : paper.steps) QVERIFY(s.odometry == s.truePose);
        Constant straight2({5, 10});
        runEpisode(task, loadProfile("reality"), Layout{}, straight2, 3, 3, &real);
        const auto& last = real.steps.back();
        QVERIFY(std::hypot(last.odometry.x - last.truePose.x, last.odometry.y - last.truePose.y) >
                0.01);
    }
};

QTEST_APPLESS_MAIN(TestEpisode)
#include "test_episode.moc"
