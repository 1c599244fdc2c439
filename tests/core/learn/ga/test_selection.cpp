// Selection: SAMUEL's moving baseline and stochastic universal sampling.
#include <QtTest>

#include <cmath>

#include "core/learn/ga/selection.h"

using namespace samuel::core;

class TestSelection : public QObject {
    Q_OBJECT
private slots:
    void baselineSequenceOfTheGuide() {
        const double stats[5][2] = {
            {46.7, 9.5}, {45.2, 13.2}, {45.9, 16.8}, {49.1, 20.4}, {59.3, 15.3}};
        const double expected[5] = {3.7, 6.5, 8.8, 10.8, 14.1};
        double b = 0;
        for (int g = 0; g < 5; ++g) {
            b = nextBaseline(b, stats[g][0], stats[g][1], 0.1);
            QVERIFY2(std::fabs(b - expected[g]) < 0.05,
                     qPrintable(QString("%1: %2").arg(g).arg(b)));
        }
    }

    void belowTheBaselineGetsNothing() {
        const auto w = baselineWeights({0.2, 0.5, 0.9}, 0.4);
        QCOMPARE(w[0], 0.0);
        QVERIFY(std::fabs(w[1] - 0.1) < 1e-12);
        Rng rng(1);
        for (int i : stochasticUniversalSampling(w, 50, rng)) QVERIFY(i != 0);
    }

    void susIsProportionalWithMinimalSpread() {
        Rng rng(9);
        const std::vector<double> w = {1, 2, 3, 4};
        for (int rep = 0; rep < 50; ++rep) {
            const auto pick = stochasticUniversalSampling(w, 10, rng);
            int count[4] = {0, 0, 0, 0};
            for (int i : pick) ++count[i];
            for (int i = 0; i < 4; ++i)
                QVERIFY(std::abs(count[i] - (i + 1)) <= 1);  // 1, 2, 3, 4 +- 1
        }
    }

    void allZeroWeightsSelectUniformly() {
        Rng rng(2);
        const auto pick = stochasticUniversalSampling({0, 0, 0, 0}, 8, rng);
        int count[4] = {0, 0, 0, 0};
        for (int i : pick) ++count[i];
        for (int c : count) QCOMPARE(c, 2);
    }

    void rankingWeights() {
        const auto w = samuel::core::rankingWeights({0.1, 0.9, 0.5}, 1.5);
        QCOMPARE(w[1], 1.5);
        QCOMPARE(w[2], 1.0);
        QCOMPARE(w[0], 0.5);
    }
};

QTEST_APPLESS_MAIN(TestSelection)
#include "test_selection.moc"
