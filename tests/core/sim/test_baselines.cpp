// The hand-coded baselines: they run, they use what they are meant to see, and they reach
// the success rates docs/results.md quotes for them.
#include <QtTest>

#include "core/learn/measure/trials.h"
#include "core/parallel.h"
#include "core/sim/baselines.h"

using namespace samuel::core;

namespace {
double successRate(const std::string& name, const Task& task, int trials) {
    const Profile profile = loadProfile("paper");
    std::vector<EpisodeResult> res(trials);
    parallelFor(res.size(), 0, [&](std::size_t t) {
        const TrialSeeds s = trialSeeds(1, Stream::User, {std::uint64_t(t)});
        auto c = makeBaseline(name);
        res[t] = runEpisode(task, profile, generateLayout(task, s.layout), *c, s.noise, s.decision);
    });
    TrialSummary sum;
    for (const auto& r : res) sum.add(r);
    return sum.successRate();
}
}  // namespace

class TestBaselines : public QObject {
    Q_OBJECT
private slots:
    void namesAreKnown() {
        for (auto n : baselineNames()) QVERIFY(makeBaseline(n) != nullptr);
        QVERIFY(makeBaseline("no-such-controller") == nullptr);
    }

    void emptyRoomGoesStraightToTheGoal() {
        Task task;
        task.obstacles.minPerRegion = task.obstacles.maxPerRegion = 0;
        const Profile profile = loadProfile("paper");
        for (auto n : baselineNames()) {
            auto c = makeBaseline(n);
            const EpisodeResult r = runEpisode(task, profile, generateLayout(task, 1), *c, 1, 1);
            QCOMPARE(r.outcome, Outcome::Success);
            // 270 in to the goal circle at 5 in/s is 54 steps.
            QVERIFY2(r.steps <= 56, qPrintable(QString::number(r.steps)));
        }
    }

    void gapSeekerSeesTheWholeRing() {
        // A gap controller that never observed the ring thinks every direction is blocked
        // and pivots; once it sees an open ring it drives.
        GapController g;
        SensorState s{};
        s.fill(0);
        QCOMPARE(g.decide(s, {}).action.speed, 0.0);
        RawSensors open;
        open.sonar.fill(240);
        open.ir.fill(24);
        g.observe(open);
        QCOMPARE(g.decide(s, {}).action.speed, 5.0);
        QCOMPARE(g.decide(s, {}).action.turn, 0.0);
        // Only the rear sector open, the goal behind and slightly right: turn right, the
        // short way round through -180.
        RawSensors rear = open;
        rear.sonar.fill(50);
        rear.sonar[8] = 240;
        g.observe(rear);
        s[size_t(Attr::Bearing)] = -175;
        QCOMPARE(g.decide(s, {}).action.turn, -40.0);
        s[size_t(Attr::Bearing)] = 175;
        QCOMPARE(g.decide(s, {}).action.turn, 40.0);
        // Squeezed between two close flanks it turns toward neither.
        open.ir[2] = open.ir[14] = 3;
        g.observe(open);
        QCOMPARE(g.decide(s, {}).action.turn, 0.0);
    }

    void successRatesOnThePaperTask() {
        // docs/results.md quotes 1000 trials; 300 keep the test quick, with margins of
        // about three standard deviations.
        const Task task;
        const double gap = successRate("gap", task, 300);
        const double side = successRate("side-aware", task, 300);
        const double heading = successRate("heading", task, 300);
        qInfo("gap %.3f side-aware %.3f heading %.3f", gap, side, heading);
        // In the room of spec §4 both reach about 90 % on 1000 trials; heading about 72 %.
        QVERIFY2(gap >= 0.85 && gap <= 0.96, qPrintable(QString::number(gap)));
        QVERIFY2(side >= 0.85 && side <= 0.96, qPrintable(QString::number(side)));
        QVERIFY2(heading >= 0.64 && heading <= 0.81, qPrintable(QString::number(heading)));
    }
};

QTEST_APPLESS_MAIN(TestBaselines)
#include "test_baselines.moc"
