// The learner: same master seed, same curve for any thread count and after a resume.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/learn/ga/learner.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"
#include "tests/support/small_experiment.h"

using namespace samuel::core;

namespace {
Experiment small() {
    return samuel::test::smallExperiment(12, 6, 6, 3, 3, 10, 20);
}
std::vector<GenerationRecord> runAll(Learner& l) {
    while (!l.finished()) l.step();
    return l.curve();
}
}  // namespace

class TestLearner : public QObject {
    Q_OBJECT
private slots:
    void recordsEveryGenerationAndCheckpoints() {
        Learner l(small(), {});
        const auto curve = runAll(l);
        QCOMPARE(curve.size(), std::size_t(7));  // generations 0..6
        for (const auto& r : curve) {
            QCOMPARE(r.checkpoint, r.generation % 3 == 0);
            QVERIFY(r.bestFitness >= r.meanFitness && r.meanFitness >= r.worstFitness);
            QVERIFY(r.minRules >= 1);
        }
        QVERIFY(l.champion().generation >= 0);
        QVERIFY(!l.champion().rules.rules.empty());
    }

    void sameCurveForOneAndTwoThreads() {
        Learner one(small(), {}, 1), two(small(), {}, 2);
        const auto a = runAll(one);
        const auto b = runAll(two);
        QVERIFY(a == b);
        QVERIFY(one.champion() == two.champion());
        QCOMPARE(printRuleSet(one.population()[3].rules), printRuleSet(two.population()[3].rules));
    }

    void explorationIsTheSameForAnyThreadCount() {
        // Thompson sampling and the credit prior draw from each trial's own decision stream,
        // so they leave the run a function of the master seed; and they do change it.
        Experiment e = small();
        e.ga.explore = 1;
        e.ga.credit.prior = 10;
        e.ga.generationMode = GenerationMode::FourPhase;
        Learner one(e, {}, 1), two(e, {}, 2);
        const auto a = runAll(one);
        QVERIFY(a == runAll(two));
        QCOMPARE(printRuleSet(one.population()[2].rules), printRuleSet(two.population()[2].rules));
        e.ga.explore = 0;
        Learner greedy(e, {}, 1);
        QVERIFY(!(runAll(greedy) == a));
    }

    void experiencePhasesRunTheirOwnTrials() {
        // four_phase: two experience phases of experience_trials each, then the re-evaluation
        // and the fitness phase of trials_per_evaluation.
        Experiment e = samuel::test::smallExperiment(6, 4, 2);
        e.ga.generationMode = GenerationMode::FourPhase;
        e.ga.experienceTrials = 9;
        Learner l(e, {});
        const auto curve = runAll(l);
        QCOMPARE(curve[2].episodes - curve[1].episodes, 6LL * (9 + 9 + 4 + 4));
        e.ga.experienceTrials = 0;  // the default: every phase has trials_per_evaluation
        Learner same(e, {});
        const auto plain = runAll(same);
        QCOMPARE(plain[2].episodes - plain[1].episodes, 6LL * 4 * 4);
    }

    void differentMasterSeedsDiffer() {
        Experiment e = small();
        e.masterSeed = 2;
        Learner a(small(), {}), b(e, {});
        QVERIFY(!(runAll(a) == runAll(b)));
    }

    void resumeGivesTheSameRun() {
        Learner whole(small(), {});
        const auto expected = runAll(whole);
        for (int stopAfter : {1, 3, 5}) {
            Learner first(small(), {});
            for (int g = 0; g < stopAfter; ++g) first.step();
            // Through text, as the checkpoint file would carry it.
            const auto cp = nlohmann::json::parse(first.checkpointJson().dump());
            Learner resumed = Learner::fromCheckpoint(cp, 2);
            QCOMPARE(resumed.generation(), stopAfter);
            QCOMPARE(QString::fromStdString(resumed.checkpointJson().dump(1)),
                     QString::fromStdString(cp.dump(1)));
            QVERIFY(runAll(resumed) == expected);
            QVERIFY(resumed.champion() == whole.champion());
        }
    }

    void rangedProfileIsTheSameForAnyThreadsAndAfterResume() {
        // Keys drawn per episode come from each trial's own stream: no thread count or resume
        // can move them.
        Experiment e = small();
        e.trainingProfile = loadProfile("general");
        e.trainingProfileName = "general";
        Learner one(e, {}, 1), two(e, {}, 2);
        const auto expected = runAll(one);
        QVERIFY(runAll(two) == expected);
        QVERIFY(two.champion() == one.champion());
        Learner first(e, {}, 2);
        for (int g = 0; g < 3; ++g) first.step();
        const auto cp = nlohmann::json::parse(first.checkpointJson().dump());
        QVERIFY(cp["experiment"]["training_profile"]["link"]["delay_s"].is_array());
        Learner resumed = Learner::fromCheckpoint(cp, 1);
        QVERIFY(runAll(resumed) == expected);
        QVERIFY(resumed.champion() == one.champion());
        // The ranges are not ignored: their low ends alone give another run.
        Experiment low = e;
        low.trainingProfile.ranges.clear();
        Learner fixed(low, {}, 2);
        QVERIFY(!(runAll(fixed) == expected));
    }

    void cancelLeavesTheLearnerUnchanged() {
        Learner l(small(), {});
        l.step();
        const auto before = l.checkpointJson();
        std::atomic<bool> cancel{true};
        QVERIFY(!l.step(&cancel));
        QCOMPARE(l.checkpointJson(), before);
    }

    void aGenerationIsAFunctionOfTheState() {
        // evolveGeneration: the same state in, the same state and record out, for any thread
        // count, and the state given is left as it was; Learner::step is that function.
        Learner l(small(), {});
        l.step();
        const LearnerState in = l.state();
        const auto rules = [](const LearnerState& s) {
            std::string text;
            for (const Member& m : s.population) text += printRuleSet(m.rules);
            return text;
        };
        const std::string before = rules(in);
        const auto a = evolveGeneration(l.experiment(), in, 1);
        const auto b = evolveGeneration(l.experiment(), in, 2);
        QVERIFY(a && b);
        QCOMPARE(a->record, b->record);
        QCOMPARE(rules(a->state), rules(b->state));
        QCOMPARE(a->state.generation, in.generation + 1);
        QCOMPARE(rules(in), before);
        QVERIFY(rules(a->state) != before);
        QCOMPARE(*l.step(), a->record);
        QCOMPARE(rules(l.state()), rules(a->state));
        std::atomic<bool> cancel{true};
        QVERIFY(!evolveGeneration(l.experiment(), l.state(), 1, &cancel));
    }

    void runDirectoryHoldsTheFiles() {
        QTemporaryDir tmp;
        const std::filesystem::path dir = tmp.filePath("run").toStdString();
        Learner l(small(), {});
        RunDirectory rd(dir, false);
        startRun(rd, l);
        while (!l.finished()) rd.record(l, *l.step(), 0.0);
        for (const char* f :
             {"experiment.json", "curve.csv", "champion.rules", "checkpoint.json", "run.log"})
            QVERIFY2(std::filesystem::exists(dir / f), f);
        const std::string csv = readTextFile(dir / "curve.csv");
        QVERIFY(csv.rfind("generation,best_fitness,mean_fitness,worst_fitness,mean_rules,", 0) ==
                0);
        QVERIFY(csv.find("test50_best_successes") != std::string::npos);
        // The file reads back into the same records (what Compare learners plots).
        QVERIFY(RunDirectory::curveFromCsv(csv) == l.curve());
        QVERIFY(l.curve().back().episodes > 0);
        QVERIFY(parseRuleFile((dir / "champion.rules").string()).ok());
        // A second run into the same folder is refused: nothing saved is overwritten.
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, RunDirectory(dir, false));
        Learner back = RunDirectory::resume(dir, 1);
        QVERIFY(back.finished());
        QVERIFY(back.curve() == l.curve());
    }

    void corruptCheckpointIsAClearError() {
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 Learner::fromCheckpoint(nlohmann::json::parse("{}")));
        auto cp = Learner(small(), {}).checkpointJson();
        cp["population"][0]["rules"] = "IF nonsense";
        try {
            Learner::fromCheckpoint(cp);
            QFAIL("expected an error");
        } catch (const std::runtime_error& e) {
            QVERIFY(std::string(e.what()).find("checkpoint") != std::string::npos);
        }
    }
};

QTEST_APPLESS_MAIN(TestLearner)
#include "test_learner.moc"
