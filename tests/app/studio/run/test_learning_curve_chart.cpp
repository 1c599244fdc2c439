// The chart: points per checkpoint, the paper overlay, baselines, PNG/SVG/CSV export.
#include <QLegendMarker>
#include <QLineSeries>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include "app/studio/run/learning_curve_chart.h"
#include "core/learn/run/run_directory.h"

using namespace samuel;

class TestLearningCurveChart : public QObject {
    Q_OBJECT
private slots:
    void plotsCheckpointsAndExports() {
        app::LearningCurveChart chart;
        chart.resize(640, 420);
        std::vector<core::GenerationRecord> curve;
        for (int g = 0; g <= 10; ++g) {
            core::GenerationRecord r;
            r.generation = g;
            r.bestFitness = 0.5 + 0.02 * g;
            r.meanFitness = 0.3 + 0.02 * g;
            r.checkpoint = g % 5 == 0;
            r.test200SuccessRate = 0.7 + 0.02 * g;
            curve.push_back(r);
        }
        chart.setCurve(curve, 10);
        QCOMPARE(chart.figurePointCount(), 3);
        core::GenerationRecord more = curve.back();
        more.generation = 11;
        more.checkpoint = true;
        chart.addRecord(more, 20);
        QTRY_COMPARE(chart.figurePointCount(), 4);  // after the batching timer

        QTemporaryDir tmp;
        QVERIFY(chart.exportImage(tmp.filePath("c.png")));
        QVERIFY(QImage(tmp.filePath("c.png")).width() > 100);
        // At a chosen size and resolution, and the chart keeps its own size afterwards.
        chart.resize(640, 400);
        QVERIFY(chart.exportImage(tmp.filePath("big.png"), QSize(900, 500), 2.0));
        QCOMPARE(QImage(tmp.filePath("big.png")).size(), QSize(1800, 1000));
        QCOMPARE(chart.size(), QSize(640, 400));
        QVERIFY(chart.exportImage(tmp.filePath("c.svg")));
        QFile svg(tmp.filePath("c.svg"));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        QVERIFY(svg.readAll().contains("<svg"));
        QVERIFY(chart.exportCsv(tmp.filePath("c.csv")));
        QFile csv(tmp.filePath("c.csv"));
        QVERIFY(csv.open(QIODevice::ReadOnly));
        QCOMPARE(csv.readAll().count('\n'), 13);  // header + 12 rows
        chart.setPaperOverlay(false);
        QVERIFY(!chart.paperOverlay());
    }

    void saysWhenTheCurveFellBelowItsStart() {
        app::LearningCurveChart chart;
        chart.resize(640, 420);
        std::vector<core::GenerationRecord> curve(11);
        for (int g = 0; g <= 10; ++g) {
            curve[std::size_t(g)].generation = g;
            curve[std::size_t(g)].checkpoint = g % 5 == 0;
        }
        curve[0].test200SuccessRate = 0.885;
        curve[5].test200SuccessRate = 0.90;
        curve[10].test200SuccessRate = 0.81;
        chart.setTestTrials(200);
        chart.setCurve(curve, 10);
        // The line run.log writes, under the title, while the last point is below the start.
        const QString note = chart.belowStartNote();
        QVERIFY2(note.startsWith("generation 10's point, 81.0 %, is 7.5 points below"),
                 qPrintable(note));
        QVERIFY(chart.chart()->title().contains("7.5 points below generation 0"));
        curve[10].test200SuccessRate = 0.89;
        chart.setCurve(curve, 10);
        QVERIFY(chart.belowStartNote().isEmpty());
        QCOMPARE(chart.chart()->title(), QString("Learning curve (Figure 2)"));
    }

    void drawsTheTransferLineAndThePolishMarks() {
        app::LearningCurveChart chart;
        chart.resize(900, 420);
        std::vector<core::GenerationRecord> curve;
        for (int g = 0; g <= 10; ++g) {
            core::GenerationRecord r;
            r.generation = g;
            r.checkpoint = g % 5 == 0;
            r.test200SuccessRate = 0.7;
            // Measured at checkpoints only; generation 5's point predates the column.
            if (r.checkpoint && g != 5) r.reality200SuccessRate = 0.6;
            r.polished = g == 4 || g == 8 ? 1 : 0;
            curve.push_back(r);
        }
        chart.setCurve(curve, 10);
        QCOMPARE(chart.transferPointCount(), 2);
        QCOMPARE(chart.polishGenerations(), QList<int>({4, 8}));
        auto legendHas = [&](const QString& name) {
            for (QLegendMarker* m : chart.chart()->legend()->markers())
                if (m->isVisible() && full(m->series()).startsWith(name)) return true;
            return false;
        };
        QVERIFY(legendHas("Same trials under reality"));
        QVERIFY(legendHas("Polished"));
        chart.setTransferShown(false);
        QCOMPARE(chart.transferPointCount(), 0);
        QVERIFY(!legendHas("Same trials under reality"));
        // A run without either shows neither in the legend.
        for (auto& r : curve) r.reality200SuccessRate = -1, r.polished = 0;
        chart.setTransferShown(true);
        chart.setCurve(curve, 10);
        QVERIFY(!legendHas("Same trials under reality") && !legendHas("Polished"));
    }

    void aMarkAtEitherEndIsDrawnWhole() {
        // The generation axis has room beyond generation 0 and the last one, and its ticks stay
        // on whole, round generations.
        app::LearningCurveChart chart;
        std::vector<core::GenerationRecord> curve(1);
        curve[0].polished = 1;  // polished at generation 0
        for (const auto& [generations, interval] :
             {std::pair{3, 1.0}, std::pair{10, 1.0}, std::pair{50, 5.0}, std::pair{200, 20.0}}) {
            chart.setCurve(curve, generations);
            const auto axes = chart.chart()->axes(Qt::Horizontal);
            QCOMPARE(axes.size(), 1);
            const auto* x = qobject_cast<QValueAxis*>(axes.first());
            QVERIFY(x);
            QVERIFY(x->min() < 0 && x->max() > generations);
            QCOMPARE(x->tickType(), QValueAxis::TicksDynamic);
            QCOMPARE(x->tickAnchor(), 0.0);
            QCOMPARE(x->tickInterval(), interval);
        }
        QCOMPARE(chart.polishGenerations(), QList<int>({0}));
    }

    static QString full(QAbstractSeries* s) {
        const QVariant f = s->property("fullName");
        return f.isValid() ? f.toString() : s->name();
    }

    void baselinesAreLabelledLinesThatToggle() {
        app::LearningCurveChart chart;
        auto baselineSeries = [&] {
            QList<QLineSeries*> out;
            for (QAbstractSeries* s : chart.chart()->series())
                if (full(s).startsWith("gap seeker") || full(s).startsWith("side-aware"))
                    out.append(static_cast<QLineSeries*>(s));
            return out;
        };
        core::BaselineScore gap{"gap", {}}, side{"side-aware", {}};
        gap.summary.trials = side.summary.trials = 200;
        gap.summary.successes = 177;
        side.summary.successes = 160;
        chart.setBaselines({gap, side});
        auto lines = baselineSeries();
        QCOMPARE(lines.size(), 2);
        QCOMPARE(full(lines[0]), QString("gap seeker 88.5 %"));
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        chart.resize(420, 220);
        // Named where they are drawn, in distinct dashes, not in the legend.
        QVERIFY(lines[0]->pen().style() != lines[1]->pen().style());
        QVERIFY(!chart.chart()->legend()->markers(lines[0]).first()->isVisible());
        QTRY_VERIFY(chart.referenceLabels().contains("gap seeker: 88.5 %"));
        QVERIFY(chart.referenceLabels().contains("side-aware: 80.0 %"));
        QVERIFY(chart.referenceLabels().contains("paper, gen. 50: 93.5 %"));
        // A chart too narrow for the full names in one legend row uses the short ones.
        QAbstractSeries* fig2 = nullptr;
        for (QAbstractSeries* s : chart.chart()->series())
            if (full(s) == "Figure 2: success (%)") fig2 = s;
        QVERIFY(fig2);
        QCOMPARE(fig2->name(), QString("Fig. 2 %"));
        auto axisTitles = [&] {
            QStringList t;
            for (QAbstractAxis* a : chart.chart()->axes(Qt::Vertical)) t << a->titleText();
            return t;
        };
        QVERIFY2(axisTitles().contains("Success (%)"), qPrintable(axisTitles().join(", ")));
        chart.resize(1600, 500);
        QCOMPARE(fig2->name(), QString("Figure 2: success (%)"));
        QVERIFY2(axisTitles().contains("Success rate (%)"), qPrintable(axisTitles().join(", ")));
        chart.resize(420, 220);
        QCOMPARE(lines[1]->count(), 2);
        QCOMPARE(lines[1]->at(0).y(), 80.0);
        // Setting them again replaces rather than adds, labels included.
        chart.setBaselines({side});
        QCOMPARE(baselineSeries().size(), 1);
        QTRY_VERIFY(!chart.referenceLabels().contains("gap seeker: 88.5 %"));
        chart.setBaselinesShown(false);
        lines = baselineSeries();
        QVERIFY(!lines[0]->isVisible());
        QVERIFY(!chart.referenceLabels().contains("side-aware: 80.0 %"));
        chart.setBaselinesShown(true);
        QVERIFY(lines[0]->isVisible());
    }

    void exportsAtAWideSizeUseTheFullNames() {
        app::LearningCurveChart chart;
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        chart.resize(420, 220);
        QAbstractSeries* fig2 = chart.chart()->series().value(2);
        QVERIFY(fig2 && full(fig2) == "Figure 2: success (%)");
        QCOMPARE(fig2->name(), QString("Fig. 2 %"));
        // During the export the chart is laid out at the export's size: the full names.
        QString during;
        connect(fig2, &QAbstractSeries::nameChanged, this, [&] {
            if (chart.width() == 1200) during = fig2->name();
        });
        QTemporaryDir tmp;
        QVERIFY(chart.exportImage(tmp.filePath("c.png"), QSize(1200, 500)));
        QCOMPARE(during, QString("Figure 2: success (%)"));
        QCOMPARE(fig2->name(), QString("Fig. 2 %"));  // and the screen's again after
    }
};

QTEST_MAIN(TestLearningCurveChart)
#include "test_learning_curve_chart.moc"
