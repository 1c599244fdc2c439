// The editor's Polish the numbers...: background search, one undoable step, numbers marked.
#include <QSignalSpy>
#include <QUndoStack>
#include <QtTest>

#include "app/studio/edit/polish_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "core/learn/polish/polish.h"
#include "core/resources.h"
#include "editor/rule_set_document.h"
#include "editor/rule_text_editor.h"

using namespace samuel;

class TestPolishDialog : public QObject {
    Q_OBJECT
private slots:
    void aWinArrivesAsOneUndoableStepWithItsNumbersMarked() {
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        QVERIFY(w.openFile(
            QString::fromStdString(core::resourcePath("seeds/cautious-crawler.rules").string()),
            true));
        const QString before = w.document()->text();
        app::PolishDialog* d = w.polishNumbers();
        QVERIFY(d);
        d->setEpisodes(4000);
        QSignalSpy done(d, &app::PolishDialog::finished);
        QVERIFY(d->start());
        QVERIFY(d->running());
        QVERIFY(!d->start());  // one search at a time
        QVERIFY(done.wait(120000));
        QVERIFY(d->result() && d->result()->improved);  // this seed's speeds are far too low
        const QString after = w.document()->text();
        QVERIFY(after != before);
        // Only numbers changed: every comment and the rule order are as written.
        for (const QString& line : before.split('\n'))
            if (line.startsWith('#')) QVERIFY(after.contains(line));
        QCOMPARE(after.count("IF "), before.count("IF "));
        QVERIFY(w.editor()->highlightedAt() >= 0);
        // For the eye (docs/images): the dialog's outcome and the editor's marked numbers.
        w.resize(1000, 560);
        w.show();
        d->show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        d->grab().save(QDir::currentPath() + "/polish-dialog.png");
        w.grab().save(QDir::currentPath() + "/polish-editor.png");
        QVERIFY(!core::changedNumbers(before.toStdString(), after.toStdString()).empty());
        w.document()->undoStack()->undo();
        QCOMPARE(w.document()->text(), before);
    }

    void nothingIsAppliedOverNewerEdits() {
        app::RuleEditorWindow w;
        w.setAskBeforeDiscarding(false);
        w.setUnsavedText("IF forward_sonar < 30 THEN turn = 20\n", "x");
        QVERIFY(!w.applyPolish("IF forward_sonar < 20 THEN turn = 20\n",
                               "IF forward_sonar < 25 THEN turn = 20\n", "won"));
        QCOMPARE(w.document()->text(), QString("IF forward_sonar < 30 THEN turn = 20\n"));
        // And a text with errors is not polished at all.
        w.setUnsavedText("IF forward_sonar < THEN\n", "y");
        w.editor()->validateNow();
        QVERIFY(!w.polishNumbers());
    }

    void aTextThatDoesNotParseIsNotPolishedAndSaysWhy() {
        // The dialog's own check: the search refuses it, the reason arrives, nothing changes.
        app::PolishDialog d("IF forward_sonar < THEN\n", [] { return core::Experiment{}; });
        QSignalSpy done(&d, &app::PolishDialog::finished);
        QSignalSpy won(&d, &app::PolishDialog::polished);
        QVERIFY(d.start());
        QVERIFY(done.wait(30000));
        QVERIFY2(d.error().contains("does not parse"), qPrintable(d.error()));
        QCOMPARE(won.count(), 0);
        QVERIFY(d.result() && !d.result()->improved);
    }

    void theChosenLinkingIsTheSearchs() {
        // bearing ±10 and turn ±20 are mirror images and turn 0 is its own: 5 genes linked so, 8
        // when only equal numbers are, 11 tokens apart.
        const QString text =
            "IF forward_ir < 8 THEN speed = 0\nIF forward_ir >= 8 THEN speed = 5\n"
            "IF bearing in [-10, 10] THEN turn = 0\nIF bearing > 10 THEN turn = 20\n"
            "IF bearing < -10 THEN turn = -20\n";
        for (const auto& [linking, genes] :
             {std::pair{core::GeneLinking::Equal, 8}, std::pair{core::GeneLinking::Mirror, 5},
              std::pair{core::GeneLinking::None, 11}}) {
            app::PolishDialog d(text, [] { return core::Experiment{}; });
            d.setEpisodes(1000);
            d.setLinking(linking);
            QSignalSpy done(&d, &app::PolishDialog::finished);
            QVERIFY(d.start());
            QVERIFY(done.wait(60000));
            QVERIFY(d.result());
            QCOMPARE(d.result()->genes, genes);
        }
    }

    void changedNumbersAreFoundWhereverTheyStand() {
        const auto c = core::changedNumbers("a 30 b -20 c 5 d 1.5", "a 35 b 20 c 15 d 1.5");
        QCOMPARE(c.size(), std::size_t(3));
        QCOMPARE(c[0], (std::pair<std::size_t, std::size_t>{2, 4}));    // 35
        QCOMPARE(c[1], (std::pair<std::size_t, std::size_t>{7, 9}));    // 20
        QCOMPARE(c[2], (std::pair<std::size_t, std::size_t>{12, 14}));  // 15
        QVERIFY(core::changedNumbers("same 1", "same 1").empty());
    }
};

QTEST_MAIN(TestPolishDialog)
#include "test_polish_dialog.moc"
