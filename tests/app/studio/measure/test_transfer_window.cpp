// The transfer view: what it measures is the core's paired measurement, drawn and exported;
// cancel, bad profiles and a missing subject are said.
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

#include "app/studio/measure/transfer_window.h"
#include "core/learn/ga/interpreter.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"

using namespace samuel;

namespace {
core::Experiment paper() {
    return core::loadExperiment(core::resourcePath("experiments/paper.experiment.json").string());
}
core::RuleSet seed() {
    return core::loadRuleSet(core::resourcePath("seeds/dodge-and-seek.rules").string());
}
QString cell(const QTableWidget* t, int r, int c) {
    return t->item(r, c) ? t->item(r, c)->text() : QString();
}
}  // namespace

class TestTransferWindow : public QObject {
    Q_OBJECT
private slots:
    void measuresWhatTheCoreMeasuresPaired() {
        app::TransferWindow w;
        const core::Experiment e = paper();
        w.setRules(seed(), e, "dodge-and-seek");
        QVERIFY(w.setProfiles({"paper", "reality"}));
        QCOMPARE(w.profiles(), (QStringList{"paper", "reality"}));
        w.setTrials(80, 5);
        QSignalSpy done(&w, &app::TransferWindow::measured);
        w.measure();
        QVERIFY(w.measuring());
        QVERIFY(done.wait(120000));
        QVERIFY(!w.measuring());
        // The same trials played here, directly.
        const core::RuleSet rs = seed();
        const auto direct = core::playOnProfiles(
            [&](const core::TrialSeeds& s, const core::Profile& p) {
                core::Interpreter in(rs, e.ga.interpreter);
                return core::runTrial(in, e.task, p, s);
            },
            {core::loadProfile("paper"), core::loadProfile("reality")}, core::userTrialSeeds(5, 80),
            1);
        QCOMPARE(int(w.results().size()), 2);
        for (std::size_t i = 0; i < 2; ++i) {
            QCOMPARE(w.results()[i].summary.successes, direct[i].summary.successes);
            QCOMPARE(w.results()[i].summary.timeouts, direct[i].summary.timeouts);
        }
        const auto* table = w.findChild<QTableWidget*>();
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(cell(table, 1, 0), QString("reality"));
        const auto paired = core::compareWithFirst(direct);
        QCOMPARE(cell(table, 1, 5), QString::asprintf("%+.1f", 100 * paired[0].table.difference()));
        QCOMPARE(cell(table, 0, 1), QString::number(100 * direct[0].summary.successRate(), 'f', 1));

        QTemporaryDir tmp;
        const QString csv = tmp.filePath("t.csv"), png = tmp.filePath("t.png");
        QVERIFY(w.exportCsv(csv));
        QVERIFY(w.exportImage(png));
        QFile f(csv);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QStringList lines = QString(f.readAll()).trimmed().split('\n');
        QCOMPARE(lines.size(), 3);
        QVERIFY(lines[0].startsWith("subject,profile,trials,success_rate"));
        QVERIFY2(lines[2].contains(",reality,80,"), qPrintable(lines[2]));
        QVERIFY2(lines[2].contains(",paper,"), qPrintable(lines[2]));  // versus
        QVERIFY(QImage(png).width() > 100);
    }

    void cancelStopsTheMeasurementAndSaysSo() {
        app::TransferWindow w;
        w.setRules(seed(), paper(), "dodge-and-seek");
        w.setTrials(20000, 1);
        QSignalSpy done(&w, &app::TransferWindow::measured);
        w.measure();
        auto* button = w.findChild<QPushButton*>("transferMeasureButton");
        QCOMPARE(button->text(), QString("Cancel"));
        button->click();
        QVERIFY(!w.measuring());
        QCOMPARE(button->text(), QString("Measure"));
        QTest::qWait(200);  // what the stopped job posted is dropped
        QVERIFY(w.results().empty());
        QCOMPARE(done.count(), 0);
        bool said = false;
        for (const QLabel* l : w.findChildren<QLabel*>()) said |= l->text().contains("Cancelled");
        QVERIFY(said);
    }

    void aProfileThatCannotBeReadIsRefusedByName() {
        app::TransferWindow w;
        const QStringList before = w.profiles();
        QString why;
        QVERIFY(!w.setProfiles({"paper", "/nowhere/profile.json"}, &why));
        QVERIFY2(why.contains("/nowhere/profile.json"), qPrintable(why));
        QCOMPARE(w.profiles(), before);
    }

    void withoutASubjectItAsksForOne() {
        app::TransferWindow w;
        w.measure();
        QVERIFY(!w.measuring());
        bool said = false;
        for (const QLabel* l : w.findChildren<QLabel*>())
            said |= l->text().contains("Choose a subject");
        QVERIFY(said);
    }
};

QTEST_MAIN(TestTransferWindow)
#include "test_transfer_window.moc"
