// The sweep window: a sweep directory's medians and bands, single runs, the table, export.
#include <QCheckBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <nlohmann/json.hpp>

#include "app/studio/measure/sweep_window.h"
#include "core/resources.h"
#include "core/sweep/sweep_run.h"
#include "core/sweep/sweep_table.h"

using namespace samuel;

class TestSweepWindow : public QObject {
    Q_OBJECT
private slots:
    void showsEachConfigurationsMedianAndItsRuns() {
        QTemporaryDir tmp;
        const std::filesystem::path dir = tmp.filePath("sweep").toStdString();
        const std::string e = core::resourcePath("experiments/paper.experiment.json").string();
        const std::filesystem::path plan = tmp.filePath("p.sweep.json").toStdString();
        nlohmann::json set = {{"ga.generations", {2}},           {"ga.population_size", {6}},
                              {"ga.trials_per_evaluation", {3}}, {"protocol.every", {1}},
                              {"protocol.candidates", {2}},      {"protocol.final_trials", {10}},
                              {"ga.alpha", {0.002, 0.01}}};
        std::ofstream(plan) << nlohmann::json{{"format", "samuel-sweep"},
                                              {"master_seeds", {1, 2}},
                                              {"configurations",
                                               {{{"name", "a"}, {"experiment", e}, {"set", set}}}}}
                                   .dump();
        std::vector<core::SweepRow> rows;
        for (const core::SweepRun& run : core::loadSweepPlan(plan).runs) {
            QVERIFY(core::runSweepItem(run, dir / run.dirName, 2, nullptr));
            rows.push_back(core::readSweepRow(run, dir / run.dirName));
        }
        core::writeFileAtomic(dir / "sweep.csv", core::sweepCsv(rows));
        core::writeFileAtomic(dir / "summary.csv", core::sweepSummaryCsv(rows));

        app::SweepWindow w;
        QString error;
        QVERIFY2(w.openSweep(QString::fromStdString(dir.string()), &error), qPrintable(error));
        QCOMPARE(w.configurationCount(), 2);  // the two values of ga.alpha
        QCOMPARE(w.runCount(), 4);
        // Per configuration: the band and the median; single runs add one line each.
        QCOMPARE(w.seriesCount(), 2 * 2);
        w.setSingleRunsShown(true);
        QCOMPARE(w.seriesCount(), 2 * 2 + 4);
        QVERIFY(w.findChild<QCheckBox*>()->isChecked());
        auto* table = w.findChild<QTableWidget*>();
        QCOMPARE(table->rowCount(), 4);
        QCOMPARE(table->item(0, 0)->text(), QString("a-1-s1"));
        QVERIFY(w.exportImage(tmp.filePath("s.png")));
        QVERIFY(QImage(tmp.filePath("s.png")).width() > 100);
        QVERIFY(w.exportCsv(tmp.filePath("s.csv")));
        QCOMPARE(QString::fromStdString(core::readTextFile(tmp.filePath("s.csv").toStdString())),
                 QString::fromStdString(core::readTextFile(dir / "summary.csv")));

        // A folder that is no sweep says so and keeps what is shown.
        QVERIFY(!w.openSweep(tmp.path(), &error));
        QVERIFY2(error.contains("sweep.csv"), qPrintable(error));
        QCOMPARE(w.runCount(), 4);
    }
};

QTEST_MAIN(TestSweepWindow)
#include "test_sweep_window.moc"
