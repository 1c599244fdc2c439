// Compare learners: run directories of SAMUEL and of the reference learner on one chart, by
// generations or by episodes; export; unreadable directories refused with the reason; and a
// policy file watched in the main window's room view.
#include <QChartView>
#include <QValueAxis>
#include <QtTest>

#include <QTemporaryDir>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/studio/measure/compare_learners_window.h"
#include "app/studio/shell/main_window.h"
#include "core/learn/run/run_directory.h"
#include "core/reference/reference_run.h"
#include "tests/support/small_experiment.h"

using namespace samuel;

namespace {

void samuelRun(const QString& dir) {
    core::Learner l(test::smallExperiment(6, 3, 4), {}, 2);
    core::RunDirectory d(dir.toStdString(), false);
    core::startRun(d, l);
    while (!l.finished()) d.record(l, *l.step(), 0);
    d.finish(l, 20);
}

void referenceRun(const QString& dir) {
    core::Experiment e;
    e.name = "ref";
    e.learner = core::LearnerKind::CmaesMlp;
    e.reference.hidden = 3;
    e.reference.population = 5;
    e.reference.trialsPerEvaluation = 4;
    e.reference.generations = 4;
    e.protocol = {2, 2, 5, 8};
    core::ReferenceLearner l(e, 2);
    core::RunDirectory d(dir.toStdString(), false);
    core::startReferenceRun(d, l);
    while (!l.finished()) core::recordReferenceRun(d, l, *l.step(), 0);
    core::finishReferenceRun(d, l, 20);
}

}  // namespace

class TestCompareLearners : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private slots:
    void initTestCase() {
        QVERIFY(tmp_.isValid());
        samuelRun(tmp_.filePath("samuel"));
        referenceRun(tmp_.filePath("reference"));
    }

    void bothLearnersOnOneChart() {
        app::CompareLearnersWindow w;
        QString error;
        QVERIFY2(w.addRun(tmp_.filePath("samuel"), &error), qPrintable(error));
        QVERIFY2(w.addRun(tmp_.filePath("reference"), &error), qPrintable(error));
        QCOMPARE(int(w.runs().size()), 2);
        QCOMPARE(w.runs()[0].learner, QString("samuel"));
        QCOMPARE(w.runs()[1].learner, QString("cmaes-mlp"));
        QVERIFY(w.runs()[1].label.contains("CMA-ES"));
        QVERIFY(w.runs()[0].freshRate >= 0 && w.runs()[1].freshRate >= 0);
        // Checkpoints at 0, 2, 4 in each run.
        QCOMPARE(w.pointCount(), 6);
        // Episodes as the learners counted them: 6 members × 3 trials, 5 candidates × 4 trials.
        QCOMPARE(w.runs()[0].curve.back().episodes, 5LL * 6 * 3);
        QCOMPARE(w.runs()[1].curve.back().episodes, 5LL * 5 * 4);
        w.setAxis(app::CompareLearnersWindow::Axis::Generations);
        QCOMPARE(w.pointCount(), 6);
        // Round ticks on the generation axis: 0, 1, 2, … here (0, 10, 20 … for 50).
        QValueAxis* gx = nullptr;
        for (QChartView* v : w.findChildren<QChartView*>())
            for (QAbstractAxis* a : v->chart()->axes(Qt::Horizontal))
                if (auto* va = qobject_cast<QValueAxis*>(a)) gx = va;
        QVERIFY(gx);
        QCOMPARE(gx->tickType(), QValueAxis::TicksDynamic);
        QCOMPARE(gx->tickAnchor(), 0.0);
        QCOMPARE(gx->tickInterval(), 1.0);
        w.removeRun(0);
        QCOMPARE(w.pointCount(), 3);
    }

    void exportsImageAndData() {
        app::CompareLearnersWindow w;
        w.addRun(tmp_.filePath("samuel"));
        w.addRun(tmp_.filePath("reference"));
        w.resize(900, 500);
        QVERIFY(w.exportImage(tmp_.filePath("c.png")));
        QVERIFY(w.exportImage(tmp_.filePath("c.svg")));
        QVERIFY(QImage(tmp_.filePath("c.png")).width() > 100);
        QVERIFY(w.exportCsv(tmp_.filePath("c.csv")));
        QFile f(tmp_.filePath("c.csv"));
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString(f.readAll()).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 1 + 6);
        QCOMPARE(lines[0], QString("run,learner,generation,episodes,test200_success_rate"));
        QVERIFY(lines.last().contains(",cmaes-mlp,4,100,"));
    }

    void unreadableRunsAreRefused() {
        app::CompareLearnersWindow w;
        QString error;
        QVERIFY(!w.addRun(tmp_.filePath("nowhere"), &error));
        QVERIFY2(error.contains("experiment.json"), qPrintable(error));
        QDir().mkpath(tmp_.filePath("broken"));
        QFile::copy(tmp_.filePath("samuel/experiment.json"),
                    tmp_.filePath("broken/experiment.json"));
        QFile c(tmp_.filePath("broken/curve.csv"));
        QVERIFY(c.open(QIODevice::WriteOnly));
        c.write(
            "generation,best_fitness,mean_fitness,worst_fitness,test50_best_successes,"
            "test200_success_rate\n0,0.5,0.4,x,,\n");
        c.close();
        QVERIFY(!w.addRun(tmp_.filePath("broken"), &error));
        QVERIFY2(error.contains("curve.csv: line 2, worst_fitness"), qPrintable(error));
        QCOMPARE(int(w.runs().size()), 0);
    }

    void mainWindowWatchesAPolicy() {
        app::MainWindow w;
        QVERIFY(w.watchPolicyFile(tmp_.filePath("reference/champion.policy.json"), true));
        QVERIFY(!w.watchPolicyFile(tmp_.filePath("samuel/curve.csv"), true));
        auto* cmp = w.compareLearners({tmp_.filePath("samuel")});
        QVERIFY(cmp->isVisible());
        QCOMPARE(int(cmp->runs().size()), 1);
        // The reference experiment is refused by the studio with directions, not run as SAMUEL.
        core::Experiment e;
        e.learner = core::LearnerKind::CmaesMlp;
        std::ofstream(tmp_.filePath("r.experiment.json").toStdString())
            << core::experimentToJson(e).dump();
        QVERIFY(!w.openExperiment(tmp_.filePath("r.experiment.json"), true));
    }
};

QTEST_MAIN(TestCompareLearners)
#include "test_compare_learners.moc"
