// The editor's File -> New from a policy...: distilled in the background, opened unsaved.
#include <QLabel>
#include <QSignalSpy>
#include <QtTest>

#include "app/studio/edit/distill_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"
#include "editor/rule_set_document.h"

using namespace samuel;

class TestDistillDialog : public QObject {
    Q_OBJECT
private slots:
    void theDistilledSetOpensAsANewUnsavedRuleSet() {
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        w.setUnsavedText(app::RuleEditorWindow::newRuleSetText(), "new");
        app::DistillDialog* d = w.newFromPolicy();
        QVERIFY(d);
        d->setRules(30);
        d->setEpisodes(10000);  // rounds and validation only: quick
        QSignalSpy done(d, &app::DistillDialog::finished);
        QVERIFY(d->start());
        QVERIFY(d->running());
        QVERIFY(!d->start());  // one at a time
        QVERIFY(done.wait(120000));
        QVERIFY2(d->error().isEmpty(), qPrintable(d->error()));
        QVERIFY(d->result());
        const QString text = w.document()->text();
        QCOMPARE(text.toStdString(), d->result()->text);
        const core::ParseResult p = core::parseRuleSet(text.toStdString());
        QVERIFY(p.ok());
        QVERIFY(p.ruleSet.rules.size() <= 30 && p.ruleSet.rules.size() >= 10);
        QVERIFY(w.filePath().isEmpty());
        QVERIFY(w.isWindowModified());  // unsaved until saved
        QVERIFY(d->findChild<QLabel*>("distillStatus")->text().startsWith("Distilled: "));
        // For the eye (docs/images): the dialog's outcome and the opened rule set.
        w.resize(1000, 560);
        w.show();
        d->show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        d->grab().save(QDir::currentPath() + "/distill-dialog.png");
        w.grab().save(QDir::currentPath() + "/distill-editor.png");
    }

    void aPolicyThatCannotBeReadSaysWhichAndWhy() {
        app::DistillDialog d([] { return core::Experiment{}; });
        d.setPolicy("/nonexistent/none.policy.json");
        QVERIFY(!d.start());
        QVERIFY2(d.findChild<QLabel*>("distillStatus")->text().contains("none.policy.json"),
                 qPrintable(d.findChild<QLabel*>("distillStatus")->text()));
        QVERIFY(!d.running());
    }

    void cancelStopsItAndSaysSo() {
        app::DistillDialog d([] { return core::Experiment{}; });
        QSignalSpy done(&d, &app::DistillDialog::finished);
        QVERIFY(d.start());
        d.cancel();
        QVERIFY(done.wait(120000));
        // Cancelled before any round finished (nothing to open, said) or after (cut short).
        if (d.result())
            QVERIFY(d.result()->cancelled);
        else
            QVERIFY2(d.error().contains("cancelled"), qPrintable(d.error()));
    }
};

QTEST_MAIN(TestDistillDialog)
#include "test_distill_dialog.moc"
