// The shipped seeds have the paper's spread of quality: best 65-80 %, worst never succeeds.
#include <QtTest>

#include <algorithm>

#include "core/learn/measure/trials.h"
#include "core/learn/run/experiment.h"
#include "core/parallel.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"

using namespace samuel::core;

class TestSeeds : public QObject {
    Q_OBJECT
private slots:
    void successBandsOnTwoHundredTrials() {
        const Experiment e = loadExperiment(resourcePath("experiments/paper.experiment.json"));
        std::vector<double> rates;
        for (const auto& file : e.seedFiles) {
            const RuleSet rs = loadRuleSet(file);
            std::vector<EpisodeResult> res(200);
            parallelFor(res.size(), 0, [&](std::size_t t) {
                res[t] = runTrial(rs, e.task, e.trainingProfile,
                                  trialSeeds(1, Stream::User, {std::uint64_t(t)}), {})
                             .result;
            });
            TrialSummary s;
            for (const auto& r : res) s.add(r);
            rates.push_back(s.successRate());
            qInfo("%s: %.1f %% success", file.c_str(), 100 * s.successRate());
        }
        QVERIFY(rates.size() >= 5);
        const double best = *std::max_element(rates.begin(), rates.end());
        const double worst = *std::min_element(rates.begin(), rates.end());
        QVERIFY2(best >= 0.65 && best <= 0.80, qPrintable(QString::number(best)));
        QCOMPARE(worst, 0.0);
        int between = 0;
        for (double r : rates) between += r > worst && r < best;
        QVERIFY(between >= 2);
    }
};

QTEST_APPLESS_MAIN(TestSeeds)
#include "test_seeds.moc"
