// The run state's words, actions and folds, as values: a late report never changes the phase a
// person chose, the time left is the pace of the generations measured, a resumed run keeps what
// is on show.
#include <QtTest>

#include "app/studio/run/generation_update.h"
#include "app/studio/run/run_state.h"

using namespace samuel::app;
using P = RunState::Phase;

namespace {
GenerationUpdate report(int generation, double session, int champion = -1) {
    GenerationUpdate u;
    u.record.generation = generation;
    u.generations = 50;
    u.elapsedSeconds = session + 100;
    u.sessionSeconds = session;
    u.champion.generation = champion;
    return u;
}
}  // namespace

class TestRunState : public QObject {
    Q_OBJECT
private slots:
    void aReportAfterStopIsFoldedIn() {
        RunState s = runstate::started("/runs/a", 50);
        QCOMPARE(statusText(s), QString("Starting generation 0 / 50…"));
        s = runstate::generationDone(s, report(19, 10, 18));
        QCOMPARE(statusText(s), QString("Generation 19 / 50"));
        s = runstate::stopped(s);
        s = runstate::generationDone(s, report(20, 10.5, 20));  // it was on its way
        QCOMPARE(s.phase, P::Stopped);
        QCOMPARE(statusText(s), QString("Stopped at generation 20 / 50"));
        QCOMPARE(timeText(s), QString("ran 1:51"));
        QCOMPARE(s.championGeneration, 20);
        QVERIFY(runActions(s, true).continueRun && runActions(s, true).start);
        QVERIFY(!runActions(s, true).stop && !runActions(s, true).pause);
        // A finished report after the stop: the run did finish.
        QCOMPARE(runstate::finished(s).phase, P::Finished);
    }

    void timeLeftIsThePaceOfWhatWasMeasured() {
        RunState s = runstate::opened("/runs/a", 12, 50, false, 60, 12);
        s = runstate::continuing(s, "/runs/a");
        QCOMPARE(statusText(s), QString("Continuing after generation 12 / 50…"));
        ResumedRun r;
        r.experiment.ga.generations = 50;
        r.generation = 13;
        r.elapsedSeconds = 60;
        s = runstate::resumed(s, r);
        QCOMPARE(s.phase, P::Running);
        QCOMPARE(statusText(s), QString("Continuing after generation 12 / 50"));
        QCOMPARE(timeText(s), QString("elapsed 1:00"));  // nothing measured yet this session
        s = runstate::generationDone(s, report(13, 2));
        s = runstate::generationDone(s, report(14, 4));
        // Two generations in 4 s; 36 to go.
        QCOMPARE(timeText(s), QString("elapsed 1:44, about 1:12 left"));
        QCOMPARE(progressValue(s), 15);
    }

    void pauseStepAndTheirWords() {
        RunState s = runstate::started("/runs/a", 50);
        QVERIFY(runActions(s, true).pause);
        s = runstate::pauseAsked(s);
        QCOMPARE(s.phase, P::Pausing);
        QVERIFY(!runActions(s, true).pause && runActions(s, true).stop);
        s = runstate::paused(s);
        QCOMPARE(statusText(s), QString("Paused before generation 0 / 50"));
        QVERIFY(runActions(s, true).step && runActions(s, true).resume);
        QVERIFY(!runActions(s, true).files);
        s = runstate::running(s);
        s = runstate::generationDone(s, report(0, 1));
        s = runstate::paused(s);
        QCOMPARE(statusText(s), QString("Paused after generation 0 / 50"));
        s = runstate::failed(runstate::stopped(s));
        QCOMPARE(statusText(s), QString("Failed after generation 0 / 50"));
        QVERIFY(!runActions(s, true).continueRun);
    }

    void aPastRunIsReadOnlyAndTitled() {
        const RunState s = runstate::opened("/runs/paper-1", 50, 50, true, 3600 + 61, 35);
        QCOMPARE(statusText(s), QString("Finished: 50 generations"));
        QCOMPARE(timeText(s), QString("ran 1:01:01"));
        QCOMPARE(progressValue(s), 51);
        QCOMPARE(titleText(s, "paper"), QString("paper · paper-1 (read-only)"));
        QVERIFY(!runActions(s, true).continueRun);
        QVERIFY(!runActions(s, false).start);  // seeds with errors
        RunState idle;
        QCOMPARE(statusText(idle), QString("Ready"));
        QCOMPARE(titleText(idle, "paper"), QString("paper"));
    }
};

QTEST_MAIN(TestRunState)
#include "test_run_state.moc"
