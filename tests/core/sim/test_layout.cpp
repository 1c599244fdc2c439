// The obstacle generator's invariants (spec §4) over many seeds.
#include <QtTest>

#include "core/random.h"
#include "core/sim/layout.h"

using namespace samuel::core;

class TestLayout : public QObject {
    Q_OBJECT
private slots:
    void invariantsOverTenThousandSeeds() {
        const Task task;
        const auto regions = obstacleRegions(task);
        int sizes[2] = {0, 0};
        for (std::uint64_t s = 0; s < 10000; ++s) {
            const Layout l = generateLayout(task, deriveSeed(s, Stream::User));
            QVERIFY2(l.boxes.size() >= 5 && l.boxes.size() <= 10, "5 to 10 boxes");
            int perRegion[5] = {0, 0, 0, 0, 0};
            for (std::size_t i = 0; i < l.boxes.size(); ++i) {
                const Box& b = l.boxes[i];
                QVERIFY(b.side == 18.0 || b.side == 30.0);
                sizes[b.side == 30.0]++;
                QVERIFY(b.minX() >= 0 && b.maxX() <= task.roomWidth);
                QVERIFY(b.minY() >= 0 && b.maxY() <= task.roomHeight);
                const Rect& r = regions[b.region];
                QVERIFY(b.minX() >= r.x0 && b.maxX() <= r.x1 && b.minY() >= r.y0 &&
                        b.maxY() <= r.y1);
                ++perRegion[b.region];
                QVERIFY(distanceToBox(b, task.startX, task.startY) >= 2 * task.robotRadius);
                QVERIFY(distanceToBox(b, task.goalX, task.goalY) >= 2 * task.robotRadius);
                for (std::size_t j = i + 1; j < l.boxes.size(); ++j)
                    QVERIFY2(!boxesOverlap(b, l.boxes[j]), "boxes overlap");
            }
            for (int c : perRegion) QVERIFY(c >= 1 && c <= 2);
        }
        // Both sizes with about equal chance.
        const double large = sizes[1] / double(sizes[0] + sizes[1]);
        QVERIFY2(large > 0.45 && large < 0.55, qPrintable(QString::number(large)));
    }

    void pureFunctionOfSeed() {
        const Task task;
        QCOMPARE(generateLayout(task, 42), generateLayout(task, 42));
        QVERIFY(!(generateLayout(task, 42) == generateLayout(task, 43)));
    }

    void regionsOverlapSlightly() {
        const Task task;
        const auto r = obstacleRegions(task);
        QCOMPARE(r.size(), std::size_t(5));
        QVERIFY(r[0].x1 > r[1].x0);  // NW and NE overlap past the middle line
        QCOMPARE(r[4].x0, 0.3 * task.roomWidth);
    }
};

QTEST_APPLESS_MAIN(TestLayout)
#include "test_layout.moc"
