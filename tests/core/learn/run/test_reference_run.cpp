// A fixed run's results never change by accident: the paper's experiment, cut to five
// generations, must give byte for byte the curve.csv and champion.rules stored in
// tests/data/paper-5 (made by `scripts/update-reference-run.sh` when a change of results is
// intended and documented). Speed work and restructuring are checked against it.
#include <QtTest>

#include "core/learn/run/experiment.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"

using namespace samuel::core;

class TestReferenceRun : public QObject {
    Q_OBJECT
private slots:
    void paperRunIsUnchanged() {
        Experiment e = loadExperiment(resourcePath("experiments/paper.experiment.json"));
        e.ga.generations = 4;
        e.protocol.every = 2;
        QTemporaryDir tmp;
        const std::filesystem::path dir = tmp.filePath("run").toStdString();
        Learner l(e, {}, 2);
        RunDirectory rd(dir, false);
        while (!l.finished()) rd.record(l, *l.step(), 0.0);
        const std::filesystem::path want = std::filesystem::path(SAMUEL_TEST_DATA) / "paper-5";
        for (const char* f : {"curve.csv", "champion.rules"}) {
            const std::string got = readTextFile(dir / f);
            const std::string expected = readTextFile(want / f);
            if (got != expected)
                QFAIL(qPrintable(QString("%1 differs from tests/data/paper-5/%1; if the change of "
                                         "results is intended, run scripts/update-reference-run.sh "
                                         "and say why in the commit:\n%2")
                                     .arg(f)
                                     .arg(QString::fromStdString(got))));
        }
    }
};

QTEST_APPLESS_MAIN(TestReferenceRun)
#include "test_reference_run.moc"
