// The instruments panel shows the ledger totals, the lineage and the strength check it is given.
#include <QTableWidget>
#include <QtTest>

#include "app/studio/run/instruments_panel.h"

using namespace samuel;

class TestInstrumentsPanel : public QObject {
    Q_OBJECT
private slots:
    void showsWhatItIsGiven() {
        app::InstrumentsPanel panel;
        QCOMPARE(panel.operatorTable()->rowCount(), 0);
        app::GenerationUpdate u;
        core::LedgerRow mutate;
        mutate.op = "mutate";
        mutate.children = 40;
        mutate.rules = 42;
        mutate.fired = 21;
        mutate.survived = 7;
        mutate.paired = 40;
        mutate.successGain = -0.125;
        core::LedgerRow cross;
        cross.op = "crossover";
        cross.children = 45;
        u.operatorTotals = {cross, mutate};
        core::LineageEntry a, b;
        a.name = "g0-1";
        b.generation = 1;
        b.name = "g1-4";
        b.parent = "g0-1";
        b.ops = "creep";
        b.paired = true;
        b.successGain = 0.05;
        u.lineage = {a, b};
        core::StrengthRow s;
        s.generation = 7;
        s.members = 12;
        s.correlation = 0.43;
        u.strengths = {s};
        panel.setUpdate(u);
        QTableWidget* ops = panel.operatorTable();
        QCOMPARE(ops->rowCount(), 2);
        QCOMPARE(ops->item(1, 0)->text(), QString("mutate"));
        QCOMPARE(ops->item(1, 3)->text(), QString("21 (50 %)"));
        QCOMPARE(ops->item(1, 6)->text(), QString("-12.5"));
        QCOMPARE(ops->item(0, 3)->text(), QString("—"));  // crossover makes no rules
        QCOMPARE(panel.lineageTable()->rowCount(), 2);
        QCOMPARE(panel.lineageTable()->item(1, 2)->text(), QString("g0-1"));
        QCOMPARE(panel.lineageTable()->item(1, 7)->text(), QString("+5.0"));
        QVERIFY(panel.strengthText().contains("0.43"));
        QVERIFY(panel.strengthText().contains("generation 7"));
        panel.clear();
        QCOMPARE(ops->rowCount(), 0);
    }
};

QTEST_MAIN(TestInstrumentsPanel)
#include "test_instruments_panel.moc"
