// One run state, told everywhere (issue 34): random sequences of what a person does (Start,
// Pause, Step, Resume, Stop, Continue, Open run, Open experiment, the end of a run, a busy
// machine), and after each step every part of the window tells the one state that holds: the
// controller's for a live run, the run's files for one that is not.
#include <QAction>
#include <QLabel>
#include <QProcess>
#include <QProgressBar>
#include <QRandomGenerator>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include "app/studio/robot/robot_panel.h"
#include "app/studio/run/population_model.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "tests/support/studio_parts.h"

using namespace samuel;
using namespace samuel::test;
using S = app::LearnerController::State;

class TestStudioRunSequences : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // Random sequences of what a person does; after each step every part tells one state.
    void randomSequencesTellOneState_data() {
        QTest::addColumn<int>("seed");
        for (int s : {11, 12, 13, 14, 15})
            QTest::newRow(qPrintable(QString("seed %1").arg(s))) << s;
    }
    void randomSequencesTellOneState() {
        QFETCH(int, seed);
        QRandomGenerator rng{quint32(seed)};
        QTemporaryDir tmp;
        const int n = 40;
        const QString exp = writeExperiment(tmp, "e.experiment.json", n);
        app::MainWindow w;
        QVERIFY(w.openExperiment(exp, true));
        QString shownDir;  // the run on show ("" after Open experiment)
        bool pauseAsked = false;
        int runs = 0;
        QStringList log;
        enum Ev {
            Start,
            Pause,
            Step,
            Resume,
            Stop,
            Continue,
            Open,
            OpenExp,
            WaitEnd,
            Busy,
            StartPaused,
            Count
        };
        static const char* names[] = {"start",   "pause",    "step",       "resume",
                                      "stop",    "continue", "open",       "openexp",
                                      "waitend", "busy",     "startpaused"};
        int pressed = 0;
        auto press = [&](const QString& text) {
            QAction* a = action(w, text);
            if (!a->isEnabled()) return false;
            a->trigger();
            return true;
        };
        for (int i = 0; i < 36; ++i) {
            // What a person can do now: the enabled actions, opening the run, waiting.
            std::vector<int> can{WaitEnd, Busy, StartPaused};
            const char* texts[] = {"Start",  "Pause", "Step one generation",
                                   "Resume", "Stop",  "Continue this run"};
            for (int e = Start; e <= Continue; ++e)
                if (action(w, texts[e])->isEnabled()) can.push_back(e), can.push_back(e);
            if (!shownDir.isEmpty() && !w.controller()->isActive()) can.push_back(Open);
            if (action(w, "Open experiment…")->isEnabled()) can.push_back(OpenExp);
            const int ev = can[rng.bounded(quint32(can.size()))];
            bool did = true;
            switch (ev) {
                case Start:
                    if ((did = action(w, "Start")->isEnabled())) {
                        shownDir = tmp.filePath(QString("run%1").arg(runs++));
                        QVERIFY(w.startRun(shownDir));
                        pauseAsked = false;
                    }
                    break;
                case Pause:
                    if ((did = press("Pause"))) pauseAsked = true;
                    break;
                case Step:
                    if ((did = press("Step one generation"))) pauseAsked = false;
                    break;
                case Resume:
                    if ((did = press("Resume"))) pauseAsked = false;
                    break;
                case Stop:
                    did = press("Stop");
                    break;
                case Continue:
                    if ((did = press("Continue this run"))) pauseAsked = false;
                    break;
                case Open:
                    if ((did = !shownDir.isEmpty() && !w.controller()->isActive())) {
                        QSignalSpy shown(&w, &app::MainWindow::runShown);
                        QSignalSpy failed(&w, &app::MainWindow::runOpenFailed);
                        QVERIFY(w.openRun(shownDir, false, true));
                        QTRY_VERIFY_WITH_TIMEOUT(shown.count() + failed.count() > 0, 30000);
                        QVERIFY(failed.isEmpty());
                    }
                    break;
                case OpenExp:
                    if ((did = action(w, "Open experiment…")->isEnabled())) {
                        QVERIFY(w.openExperiment(exp, true));
                        shownDir.clear();
                    }
                    break;
                case WaitEnd:
                    QTRY_VERIFY_WITH_TIMEOUT(w.controller()->state() != S::Running || pauseAsked,
                                             60000);
                    break;
                case Busy:
                    busy(int(rng.bounded(400)));
                    break;
                case StartPaused:
                    w.controller()->setStartPaused(!w.controller()->startPaused());
                    break;
            }
            pressed += did && ev < WaitEnd;
            const QString tried = did ? QString(names[ev]) : "(" + QString(names[ev]) + ")";
            log << tried;
            // What a person sees a moment later (reports on their way have arrived).
            QTest::qWait(20 + int(rng.bounded(200)));
            const QString where = QString("seed %1, events %2").arg(seed).arg(log.join(" "));
            checkOneState(w, shownDir, n, pauseAsked, where);
            if (QTest::currentTestFailed()) return;
            const S st = w.controller()->state();
            if (st != S::Running) pauseAsked = false;
        }
        qInfo("%s", qPrintable(QString("seed %1: %2 runs, %3 actions taken: %4")
                                   .arg(seed)
                                   .arg(runs)
                                   .arg(pressed)
                                   .arg(log.join(" "))));
        if (w.controller()->isActive()) action(w, "Stop")->trigger();
    }

private:
    // Every part against the truth: the controller for a live run, the files for one that is
    // not.
    void checkOneState(app::MainWindow& w, const QString& dir, int n, bool pauseAsked,
                       const QString& where) {
        const S st = w.controller()->state();
        const bool active = w.controller()->isActive();
        const QString words = statusWords(w), time = timeWords(w);
        auto say = [&](const QString& what) {
            return qPrintable(
                QString("%1 — %2 (words '%3', time '%4')").arg(where, what, words, time));
        };
        QVERIFY2(action(w, "Start")->isEnabled() == !active, say("Start"));
        QVERIFY2(action(w, "Stop")->isEnabled() == active, say("Stop"));
        QVERIFY2(action(w, "Pause")->isEnabled() == (st == S::Running && !pauseAsked),
                 say("Pause"));
        QVERIFY2(action(w, "Resume")->isEnabled() == (st == S::Paused), say("Resume"));
        QVERIFY2(action(w, "Step one generation")->isEnabled() == (st == S::Paused), say("Step"));
        QVERIFY2(action(w, "Open experiment…")->isEnabled() == !active, say("Open"));
        QVERIFY2(time.contains("left") <= active, say("time left while nothing runs"));
        if (dir.isEmpty()) {
            QVERIFY2(!active, say("a run without a directory"));
            QVERIFY2(words == "Ready", say("an experiment, no run"));
            QVERIFY2(!w.robotPanel()->deployable().has_value(), say("a champion of no run"));
            QVERIFY2(!action(w, "Continue this run")->isEnabled(), say("Continue"));
            return;
        }
        QVERIFY2(w.runDir() == dir, say("the run directory"));
        if (active) {
            QVERIFY2(!action(w, "Continue this run")->isEnabled(), say("Continue while live"));
            if (st == S::Paused)
                QVERIFY2(words.startsWith("Paused "), say("paused"));
            else
                QVERIFY2(words.startsWith("Generation ") || words.startsWith("Starting ") ||
                             words.startsWith("Continuing ") || words.startsWith("Running ") ||
                             words.startsWith("Pausing "),
                         say("running"));
            if (st == S::Paused) {
                const OnDisk d = onDisk(dir);  // a paused run is saved as it stands
                QVERIFY2(
                    words == (d.generation < 0 ? "Paused before generation " + of(0, n)
                                               : "Paused after generation " + of(d.generation, n)),
                    say(QString("paused, files at %1").arg(d.generation)));
            }
            return;
        }
        OnDisk d;
        try {
            d = onDisk(dir);
        } catch (const std::exception& e) {
            QFAIL(say(QString("the run's files: ") + e.what()));
        }
        const QString expected = d.finished ? QString("Finished: %1 generations").arg(n)
                                 : d.generation < 0
                                     ? "Stopped before generation " + of(0, n)
                                     : "Stopped at generation " + of(d.generation, n);
        QVERIFY2(words == expected, say("not running: expected '" + expected + "'"));
        QVERIFY2(action(w, "Continue this run")->isEnabled() == !d.finished,
                 say("Continue of a stopped run"));
        QVERIFY2(w.findChild<QProgressBar*>("runProgress")->value() ==
                     (d.finished ? n + 1 : d.generation + 1),
                 say("progress"));
        if (d.generation >= 0)
            QVERIFY2(w.populationModel()->rowCount() == 6, say("the population on show"));
        const auto& dep = w.robotPanel()->deployable();
        if (d.champion < 0) {
            QVERIFY2(!dep.has_value(), say("a champion before the first checkpoint"));
            return;
        }
        QVERIFY2(
            dep.has_value() && dep->generation == d.champion,
            say(QString("Deploy sends generation %1's champion").arg(dep ? dep->generation : -1)));
        QVERIFY2(
            w.robotPanel()->deployableText().contains(QString("generation %1").arg(d.champion)),
            say(w.robotPanel()->deployableText()));
        QVERIFY2(roomCaption(w).startsWith(QString("Champion from generation %1 ").arg(d.champion)),
                 say("room view: " + roomCaption(w)));
        const core::RuleSet onFile = core::loadRuleSet((dir + "/champion.rules").toStdString());
        QVERIFY2(core::printRuleSet(dep->rules) == core::printRuleSet(onFile),
                 say("Deploy sends champion.rules"));
    }
};

QTEST_MAIN(TestStudioRunSequences)
#include "test_studio_run_sequences.moc"
