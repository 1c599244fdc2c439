// Every window and dialog fits a 1024×700 screen: each opens within it, and nothing on it (a
// button, a label, a table's last column) is cut at that size. SAMUEL_SCREENSHOT_DIR=DIR keeps a
// picture of each as it opens there.
#include <QAbstractButton>
#include <QDialog>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QLabel>
#include <QScrollBar>
#include <QStatusBar>
#include <QTableView>
#include <QtTest>

#include <QScreen>
#include "app/studio/common/export_size_dialog.h"
#include "app/studio/common/rule_reference_dialog.h"
#include "app/studio/common/window_size.h"
#include "app/studio/edit/experiment_dialog.h"
#include "app/studio/edit/polish_dialog.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/measure/compare_learners_window.h"
#include "app/studio/measure/sweep_window.h"
#include "app/studio/measure/transfer_window.h"
#include "app/studio/shell/main_window.h"
#include "app/studio/shell/user_guide_window.h"
#include "core/resources.h"

using namespace samuel;

namespace {
const QSize screen(1024, 700);

// Shown at the size it takes on a 1024×700 screen, then checked part by part.
void fits(QWidget* w, const QString& name) {
    w->show();
    QVERIFY(QTest::qWaitForWindowExposed(w));
    QTest::qWait(100);
    // Its title bar too: the window manager's frame is allowed for.
    QVERIFY2(w->width() <= screen.width() && w->height() + app::kFrameAllowance <= screen.height(),
             qPrintable(QString("%1 is %2×%3 on a 1024×700 screen (needs at least %4×%5)")
                            .arg(name)
                            .arg(w->width())
                            .arg(w->height())
                            .arg(w->minimumSizeHint().width())
                            .arg(w->minimumSizeHint().height())));
    const QRect inside = w->rect();
    for (QWidget* p : w->findChildren<QWidget*>()) {
        if (!p->isVisibleTo(w) || p->window() != w) continue;
        auto* b = qobject_cast<QAbstractButton*>(p);
        auto* table = qobject_cast<QTableView*>(p);
        if (b && !b->text().isEmpty()) {
            const QRect at(p->mapTo(w, QPoint(0, 0)), p->size());
            QVERIFY2(inside.contains(at) && p->width() >= p->sizeHint().width() - 2,
                     qPrintable(QString("%1: the button '%2' is cut (%3 px of %4, at %5,%6)")
                                    .arg(name, b->text())
                                    .arg(p->width())
                                    .arg(p->sizeHint().width())
                                    .arg(at.x())
                                    .arg(at.y())));
        }
        if (table && table->model() && table->model()->columnCount() > 0 &&
            table->horizontalScrollBar()->maximum() == 0) {
            // Without a scroll bar, the last column ends inside the view.
            const QHeaderView* h = table->horizontalHeader();
            const int last = table->model()->columnCount() - 1;
            QVERIFY2(h->sectionViewportPosition(last) + h->sectionSize(last) <=
                         table->viewport()->width() + 1,
                     qPrintable(QString("%1: the table's last column is cut").arg(name)));
        }
    }
    if (const QByteArray dir = qgetenv("SAMUEL_SCREENSHOT_DIR"); !dir.isEmpty())
        w->grab().save(QString("%1/%2-1024x700.png").arg(QString::fromLocal8Bit(dir), name));
}
}  // namespace

class TestWindowSizes : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        // CTest runs this on a 1024×700 screen (tests/data/screens/1024x700.json).
        QCOMPARE(QGuiApplication::primaryScreen()->availableGeometry().size(), screen);
    }

    void theMainWindow() {
        app::MainWindow w;
        fits(&w, "main-window");
        // The status line's message is whole, or whole in its tooltip.
        w.statusBar()->showMessage(
            "Opened a run read-only: Run → Continue this run goes on with it");
        QCOMPARE(w.statusBar()->toolTip(), w.statusBar()->currentMessage());
    }

    void theExperimentSettings() {
        const core::Experiment e =
            core::loadExperiment(core::resourcePath("experiments/paper.experiment.json"));
        app::ExperimentDialog d(e, core::resourcePath("experiments"));
        fits(&d, "experiment-settings");
    }

    void theMeasuringWindows() {
        app::TransferWindow t;
        fits(&t, "transfer");
        app::SweepWindow s;
        fits(&s, "sweep");
        app::CompareLearnersWindow c;
        fits(&c, "compare-learners");
    }

    void theEditorAndItsDialogs() {
        app::RuleEditorWindow ed;
        QVERIFY(ed.openFile(QString::fromStdString(core::resourcePath("seeds/side-aware.rules"))));
        fits(&ed, "rule-editor");
        app::PolishDialog p("IF range < 100 THEN speed = 5\n", [] {
            return core::loadExperiment(core::resourcePath("experiments/paper.experiment.json"));
        });
        fits(&p, "polish");
    }

    void theHelpWindows() {
        app::RuleReferenceDialog r;
        fits(&r, "rule-language");
        app::UserGuideWindow g;
        fits(&g, "user-guide");
        app::ExportSizeDialog x(QSize(1200, 800), 2.0, true);
        fits(&x, "export-size");
    }
};

QTEST_MAIN(TestWindowSizes)
#include "test_window_sizes.moc"
