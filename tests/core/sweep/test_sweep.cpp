// Sweep plans expanded, and the tables' figures (issue #28).
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <fstream>

#include "core/resources.h"
#include "core/sweep/sweep_plan.h"
#include "core/sweep/sweep_table.h"

using namespace samuel::core;

namespace {
std::filesystem::path writePlan(const QTemporaryDir& tmp, const std::string& text) {
    const std::filesystem::path p = tmp.filePath("p.sweep.json").toStdString();
    std::ofstream(p) << text;
    return p;
}
}  // namespace

class TestSweep : public QObject {
    Q_OBJECT
private slots:
    void aPlanExpandsIntoEveryCombinationAndSeed() {
        QTemporaryDir tmp;
        const std::string e = resourcePath("experiments/paper.experiment.json").string();
        const SweepPlan plan = loadSweepPlan(writePlan(tmp, R"({"format": "samuel-sweep",
            "configurations": [
              {"name": "a", "experiment": ")" + e + R"(",
               "set": {"ga.alpha": [0.002, 0.01], "ga.generations": [3, 4, 5]}},
              {"name": "b", "experiment": ")" + e + R"("}],
            "master_seeds": [7, 8]})"));
        QCOMPARE(plan.name, std::string("p"));
        QCOMPARE(plan.runs.size(), std::size_t(2 * 3 * 2 + 2));
        // The first key varies slowest; seeds innermost.
        QCOMPARE(plan.runs[0].dirName, std::string("a-1-s7"));
        QCOMPARE(plan.runs[1].dirName, std::string("a-1-s8"));
        QCOMPARE(plan.runs[0].overrides, std::string("ga.alpha=0.002;ga.generations=3"));
        QCOMPARE(plan.runs[2].overrides, std::string("ga.alpha=0.002;ga.generations=4"));
        QCOMPARE(plan.runs[6].overrides, std::string("ga.alpha=0.01;ga.generations=3"));
        QCOMPARE(plan.runs[6].experiment.ga.credit.alpha, 0.01);
        QCOMPARE(plan.runs[2].experiment.ga.generations, 4);
        QCOMPARE(plan.runs[1].experiment.masterSeed, std::uint64_t(8));
        QCOMPARE(plan.runs.back().dirName, std::string("b-s8"));
        QVERIFY(plan.runs.back().overrides.empty());
    }

    void aBadValueNamesTheRunAndTheKey() {
        QTemporaryDir tmp;
        const std::string e = resourcePath("experiments/paper.experiment.json").string();
        try {
            loadSweepPlan(writePlan(tmp, R"({"format": "samuel-sweep", "master_seeds": [1],
                "configurations": [{"name": "a", "experiment": ")" +
                                             e + R"(",
                                    "set": {"ga.population_size": [1]}}]})"));
            QFAIL("accepted");
        } catch (const std::runtime_error& ex) {
            const std::string m = ex.what();
            QVERIFY2(m.find("ga.population_size") != std::string::npos, m.c_str());
            QVERIFY2(m.find("configurations[0] (a, ga.population_size=1)") != std::string::npos,
                     m.c_str());
        }
    }

    void theShippedPlansRead() {
        int plans = 0;
        for (const auto& f : std::filesystem::directory_iterator(resourcePath("sweeps"))) {
            const SweepPlan plan = loadSweepPlan(f.path());
            QVERIFY2(plan.runs.size() >= 10, f.path().c_str());
            ++plans;
        }
        QVERIFY(plans >= 3);
    }

    void quantilesInterpolateAndTheTablesAgree() {
        QCOMPARE(quantile({1, 2, 3, 4}, 0.5), 2.5);
        QCOMPARE(quantile({4, 1, 3, 2}, 0.25), 1.75);
        QCOMPARE(quantile({5}, 0.75), 5.0);
        QVERIFY(std::isnan(quantile({}, 0.5)));
        SweepRow a, b;
        a.run = "x-s1", b.run = "x-s2";
        a.configuration = b.configuration = "x";
        a.overrides = b.overrides = "ga.alpha=0.1;protocol.every=[1,2]";
        a.points = {{0, 0.5}, {5, 0.7}};
        b.points = {{0, 0.7}};
        a.championFresh = 0.6, b.championFresh = 0.8;
        const std::string csv = sweepCsv({a, b});
        QVERIFY(csv.rfind("run,configuration,overrides,master_seed,fig2_g0,fig2_g5,", 0) == 0);
        // A field with a comma is quoted; a point a run did not measure is empty.
        QVERIFY(csv.find("\"ga.alpha=0.1;protocol.every=[1,2]\"") != std::string::npos);
        QVERIFY(csv.find(",0.7,,") != std::string::npos);
        const std::string summary = sweepSummaryCsv({a, b});
        QVERIFY2(summary.find(",2,0.6,0.55,0.65,0.7,0.7,0.7,") != std::string::npos,
                 summary.c_str());
        QVERIFY(summary.find(",0.7,0.65,0.75") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(TestSweep)
#include "test_sweep.moc"
