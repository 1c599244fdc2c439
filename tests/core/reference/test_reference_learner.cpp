// The reference learner: same records for any thread count, after a resume from a checkpoint
// (through its text), and after a cancelled generation; its experiment keys; and that CMA-ES
// does improve the policy on a small budget.
#include <QtTest>

#include <nlohmann/json.hpp>

#include "core/reference/reference_learner.h"

using namespace samuel::core;

namespace {

Experiment small(int generations = 4) {
    Experiment e;
    e.name = "reference-test";
    e.learner = LearnerKind::CmaesMlp;
    e.reference.hidden = 4;
    e.reference.population = 6;
    e.reference.trialsPerEvaluation = 6;
    e.reference.redrawEvery = 2;
    e.reference.generations = generations;
    e.protocol.every = 2;
    e.protocol.candidates = 3;
    e.protocol.screenTrials = 5;
    e.protocol.finalTrials = 8;
    return e;
}

std::vector<GenerationRecord> runAll(ReferenceLearner& l) {
    while (!l.finished())
        if (!l.step()) throw std::logic_error("a step without cancel must finish");
    return l.curve();
}

}  // namespace

class TestReferenceLearner : public QObject {
    Q_OBJECT
private slots:
    void sameForAnyThreadCount() {
        ReferenceLearner one(small(), 1), two(small(), 2);
        const auto a = runAll(one);
        const auto b = runAll(two);
        QCOMPARE(a.size(), std::size_t(5));
        QVERIFY(a == b);
        QCOMPARE(one.champion().policy.weights, two.champion().policy.weights);
        QCOMPARE(one.meanPolicy().weights, two.meanPolicy().weights);
        QCOMPARE(a.back().episodes, 5LL * 6 * 6);
        QVERIFY(a[0].checkpoint && !a[1].checkpoint && a[2].checkpoint && a[4].checkpoint);
    }

    void resumeGivesTheSameRun() {
        ReferenceLearner whole(small(), 2);
        const auto expected = runAll(whole);
        ReferenceLearner first(small(), 1);
        first.step();
        first.step();
        first.step();
        // Through the checkpoint's text, as a run directory holds it.
        const std::string text = first.checkpointJson().dump();
        ReferenceLearner rest = ReferenceLearner::fromCheckpoint(nlohmann::json::parse(text), 2);
        QCOMPARE(rest.generation(), 3);
        const auto resumed = runAll(rest);
        QVERIFY(resumed == expected);
        QCOMPARE(rest.champion().policy.weights, whole.champion().policy.weights);
    }

    void cancelLeavesTheLearnerUnchanged() {
        ReferenceLearner whole(small(), 1);
        const auto expected = runAll(whole);
        ReferenceLearner l(small(), 1);
        l.step();
        std::atomic<bool> cancel{true};
        QVERIFY(!l.step(&cancel).has_value());
        QCOMPARE(l.generation(), 1);
        QVERIFY(runAll(l) == expected);
    }

    void badCheckpointsAreRefused() {
        ReferenceLearner l(small(), 1);
        l.step();
        nlohmann::json j = l.checkpointJson();
        j["cmaes"] = "bm90IGFuIGFyY2hpdmU=";  // base64 of "not an archive"
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, ReferenceLearner::fromCheckpoint(j));
        j = l.checkpointJson();
        j["mean"] = std::vector<double>(3, 0.0);
        QVERIFY_THROWS_EXCEPTION(std::runtime_error, ReferenceLearner::fromCheckpoint(j));
        QVERIFY_THROWS_EXCEPTION(std::runtime_error,
                                 ReferenceLearner::fromCheckpoint(nlohmann::json{{"format", "x"}}));
    }

    void experimentKeys() {
        const Experiment e = small();
        ConfigErrors errors;
        const Experiment back = experimentFromJson(experimentToJson(e), ".", errors);
        QVERIFY2(errors.empty(), errors.join("round trip").c_str());
        QVERIFY(back.learner == LearnerKind::CmaesMlp);
        QVERIFY(back.reference == e.reference);
        nlohmann::json j = experimentToJson(e);
        j["reference"]["population"] = 2;
        j["reference"]["inputs"] = "lidar";
        j["learner"] = "ppo";
        ConfigErrors bad;
        experimentFromJson(j, ".", bad);
        const std::string all = bad.join("x");
        QVERIFY2(all.find("reference.population") != std::string::npos, all.c_str());
        QVERIFY2(all.find("reference.inputs") != std::string::npos, all.c_str());
        QVERIFY2(all.find("learner") != std::string::npos, all.c_str());
        // SAMUEL's experiments are written without the reference keys.
        QVERIFY(!experimentToJson(Experiment{}).contains("reference"));
    }

    void anEpisodeBudgetEndsTheRun() {
        Experiment e = small(50);
        e.reference.episodes = 100;  // 6 candidates × 6 trials = 36 a generation: 2 of them
        ReferenceLearner l(e, 1);
        QCOMPARE(l.lastGeneration(), 1);
        const auto curve = runAll(l);
        QCOMPARE(curve.size(), std::size_t(2));
        QVERIFY(curve.back().checkpoint);  // the last generation is always measured
        QCOMPARE(curve.back().episodes, 72LL);
        e.reference.episodes = 10;  // less than one generation: generation 0 still runs
        QCOMPARE(ReferenceLearner(e, 1).lastGeneration(), 0);
    }

    void cmaesImprovesThePolicy() {
        Experiment e = small(12);
        e.reference.population = 10;
        e.reference.trialsPerEvaluation = 12;
        e.reference.redrawEvery = 100;  // one set of layouts: the fitness is comparable
        ReferenceLearner l(e, 2);
        const auto curve = runAll(l);
        auto meanOf = [&](std::size_t from, std::size_t to) {
            double s = 0;
            for (std::size_t g = from; g < to; ++g) s += curve[g].meanFitness;
            return s / double(to - from);
        };
        QVERIFY2(meanOf(9, 13) > 1.5 * meanOf(0, 3),
                 qPrintable(QString("mean payoff %1 -> %2").arg(meanOf(0, 3)).arg(meanOf(9, 13))));
    }
};

QTEST_APPLESS_MAIN(TestReferenceLearner)
#include "test_reference_learner.moc"
