// Wilson, Newcombe (paired) and exact McNemar against worked values from the literature.
#include <QtTest>

#include "core/learn/measure/stats.h"

using namespace samuel::core;

class TestStats : public QObject {
    Q_OBJECT
private slots:
    void wilsonMatchesWorkedValues() {
        // The paper's robot tally, 14 of 15: about [0.702, 0.988].
        const Interval w = wilson(14, 15);
        QVERIFY2(std::fabs(w.lo - 0.7018) < 5e-4, QByteArray::number(w.lo));
        QVERIFY2(std::fabs(w.hi - 0.9881) < 5e-4, QByteArray::number(w.hi));
        // Newcombe 1998 (independent proportions), 81 of 263: [0.2553, 0.3662].
        const Interval v = wilson(81, 263);
        QVERIFY(std::fabs(v.lo - 0.2553) < 5e-4 && std::fabs(v.hi - 0.3662) < 5e-4);
        // Edges: all and none stay inside [0, 1]; no trials say nothing.
        QCOMPARE(wilson(15, 15).hi, 1.0);
        QCOMPARE(wilson(0, 15).lo, 0.0);
        QVERIFY(wilson(0, 15).hi > 0.2);
        QCOMPARE(wilson(0, 0).lo, 0.0);
        QCOMPARE(wilson(0, 0).hi, 1.0);
    }

    void newcombePairedMatchesWorkedValues() {
        // a = 8, b = 5, c = 4, d = 9 (n = 26), by hand: p1 = 13/26, p2 = 12/26, Wilson
        // [0.3219, 0.6781] and [0.2875, 0.6432], phi = (72 - 20) / sqrt(13 * 13 * 12 * 14) =
        // 0.3086; L = 1/26 - sqrt(0.1781^2 - 2 phi 0.1781 * 0.1817 + 0.1817^2) = -0.1752,
        // U = 1/26 + sqrt(0.1781^2 - 2 phi 0.1781 * 0.1740 + 0.1740^2) = 0.2463 (method 10 as
        // MKinfer's binomDiffCI(paired, "wilson") computes it; phi uncorrected).
        const PairedTable t{8, 5, 4, 9};
        QCOMPARE(t.n(), 26);
        QVERIFY(std::fabs(t.difference() - 0.0385) < 5e-5);
        const Interval i = newcombePaired(t);
        QVERIFY2(std::fabs(i.lo + 0.1752) < 5e-4, QByteArray::number(i.lo));
        QVERIFY2(std::fabs(i.hi - 0.2463) < 5e-4, QByteArray::number(i.hi));
        // Independent samples would be wider: the pairs' positive correlation narrows it.
        QVERIFY(i.hi - i.lo < 0.2884 + 0.2184);
        // Swapping the settings mirrors the interval.
        const Interval m = newcombePaired({8, 4, 5, 9});
        QVERIFY(std::fabs(m.lo + i.hi) < 1e-12 && std::fabs(m.hi + i.lo) < 1e-12);
        // Identical outcomes: no difference, a narrow interval around it.
        const Interval same = newcombePaired({900, 0, 0, 100});
        QVERIFY(same.lo <= 0 && same.hi >= 0 && same.hi - same.lo < 0.02);
        QCOMPARE(newcombePaired({}).lo, -1.0);
    }

    void mcnemarExactMatchesTheBinomial() {
        QCOMPARE(mcnemarExact(5, 4), 1.0);
        QCOMPARE(mcnemarExact(0, 0), 1.0);
        // b = 0, c = 6: 2 / 2^6.
        QVERIFY(std::fabs(mcnemarExact(0, 6) - 2.0 / 64) < 1e-12);
        // b = 2, c = 10: 2 (1 + 12 + 66) / 4096 = 0.03857.
        QVERIFY(std::fabs(mcnemarExact(2, 10) - 158.0 / 4096) < 1e-12);
        QVERIFY(std::fabs(mcnemarExact(10, 2) - mcnemarExact(2, 10)) < 1e-15);
        // Large counts neither overflow nor leave [0, 1].
        const double p = mcnemarExact(4000, 4300);
        QVERIFY(p > 0 && p < 0.05);
        QCOMPARE(mcnemarExact(5000, 5000), 1.0);
    }
};

QTEST_APPLESS_MAIN(TestStats)
#include "test_stats.moc"
