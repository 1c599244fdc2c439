// The experiment panel: edits reach the experiment, and what the reader refuses is refused
// here with the reader's own message (key and reason); nothing changes until it is valid.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSpinBox>
#include <QtTest>

#include "app/studio/edit/experiment_dialog.h"
#include "tests/support/small_experiment.h"

using namespace samuel;

class TestExperimentDialog : public QObject {
    Q_OBJECT
private slots:
    void editsApplyAndBadValuesAreRefusedWithTheirKey() {
        const core::Experiment e = test::smallExperiment(10, 4, 3);
        app::ExperimentDialog d(e, ".");
        QVERIFY(d.apply());  // unchanged: valid
        QCOMPARE(d.experiment().ga.populationSize, 10);
        d.populationBox()->setValue(12);
        d.generationsBox()->setValue(7);
        QVERIFY(d.apply());
        QCOMPARE(d.experiment().ga.populationSize, 12);
        QCOMPARE(d.experiment().ga.generations, 7);
        QCOMPARE(d.experiment().seedFiles, e.seedFiles);  // what the form does not show stays
        d.elitismBox()->setValue(12);                     // elitism must stay below the population
        QVERIFY(!d.apply());
        QVERIFY2(d.errors().contains("ga.elitism"), qPrintable(d.errors()));
        QCOMPARE(d.experiment().ga.elitism, e.ga.elitism);  // the last valid edit holds
        d.elitismBox()->setValue(2);
        QVERIFY(d.apply());
        QVERIFY(d.errors().isEmpty());
        QCOMPARE(d.experiment().ga.elitism, 2);
        // For a look at the panel: SAMUEL_TEST_SHOTS=DIR saves it there.
        if (const QByteArray dir = qgetenv("SAMUEL_TEST_SHOTS"); !dir.isEmpty()) {
            d.elitismBox()->setValue(12);
            d.apply();
            d.show();
            QVERIFY(QTest::qWaitForWindowExposed(&d));
            QVERIFY(d.grab().save(QString(dir) + "/experiment-dialog.png"));
        }
    }

    void theRoomsChoicesAreEditedAndUntouchedOnesStayExact() {
        core::Experiment e = test::smallExperiment(10, 4, 3);
        e.task.obstacles.quarterOverlap = 0.0512;  // finer than the panel shows
        app::ExperimentDialog d(e, ".");
        auto* centre = d.findChild<QDoubleSpinBox*>("centreFraction");
        auto* overlap = d.findChild<QDoubleSpinBox*>("quarterOverlap");
        auto* clearance = d.findChild<QDoubleSpinBox*>("clearance");
        QVERIFY(centre && overlap && clearance);
        QCOMPARE(centre->value(), 40.0);  // shown as a percentage of the side
        QVERIFY(d.apply());
        QCOMPARE(d.experiment().task.obstacles.quarterOverlap, 0.0512);  // not rounded away
        centre->setValue(20);
        clearance->setValue(37);
        QVERIFY2(d.apply(), qPrintable(d.errors()));
        QCOMPARE(d.experiment().task.obstacles.centreFraction, 0.2);
        QCOMPARE(d.experiment().task.obstacles.clearance, 37.0);
        QCOMPARE(d.experiment().task.obstacles.quarterOverlap, 0.0512);
        overlap->setValue(10);
        QVERIFY(d.apply());
        QCOMPARE(d.experiment().task.obstacles.quarterOverlap, 0.1);
    }

    void anUnknownProfileNamesTheKey() {
        app::ExperimentDialog d(test::smallExperiment(10, 4, 3), ".");
        auto* training = d.findChild<QComboBox*>("trainingProfile");
        QVERIFY(training && d.findChild<QComboBox*>("testProfile"));
        QVERIFY(training->findText("paper") >= 0);
        QVERIFY(training->findText("reality") >= 0);
        training->setCurrentText("no-such-profile");
        QVERIFY(!d.apply());
        QVERIFY2(d.errors().contains("training_profile"), qPrintable(d.errors()));
        training->setCurrentText("reality");
        QVERIFY2(d.apply(), qPrintable(d.errors()));
        QCOMPARE(QString::fromStdString(d.experiment().trainingProfileName), QString("reality"));
    }
};

QTEST_MAIN(TestExperimentDialog)
#include "test_experiment_dialog.moc"
