// --compare, --sweep and --transfer: windows of their own, and their screenshots.
#include "app/studio/shell/own_windows.h"

#include <QApplication>
#include <QTimer>
#include <cstdio>

#include "app/studio/measure/compare_learners_window.h"
#include "app/studio/measure/sweep_window.h"
#include "app/studio/measure/transfer_window.h"
#include "app/studio/shell/main_window.h"

namespace samuel::app {

namespace {

void shoot(QWidget* window, const QString& file, int delay) {
    QTimer::singleShot(delay, window, [window, file] {
        window->grab().save(file);
        std::fprintf(stderr, "screenshot saved to %s\n", qPrintable(file));
        QApplication::exit(0);
    });
}

// --transfer: the view on the champion, measured at once (after --open's run is shown).
std::optional<int> openTransferView(MainWindow& w, const StudioCommand& c) {
    const QStringList profiles = c.transfer.split(',', Qt::SkipEmptyParts);
    const QString file = c.screenshot;
    const int delay = c.screenshotDelay + 500;
    auto open = [&w, profiles, file, delay] {
        QString error;
        TransferWindow* t = w.openTransfer(profiles, &error);
        if (!t) {
            std::fprintf(stderr, "samuel-studio: --transfer: %s\n", qPrintable(error));
            QApplication::exit(1);
            return;
        }
        if (!file.isEmpty())
            QObject::connect(t, &TransferWindow::measured, t,
                             [t, file, delay] { shoot(t, file, delay); });
        t->measure();
    };
    if (!c.openRun.isEmpty())
        QObject::connect(&w, &MainWindow::runShown, &w, open, Qt::SingleShotConnection);
    else
        QTimer::singleShot(0, &w, open);
    return std::nullopt;
}

}  // namespace

std::optional<int> openOwnWindows(MainWindow& w, const StudioCommand& c) {
    const QString file = c.screenshot;
    const int delay = c.screenshotDelay + 500;
    if (!c.compare.isEmpty()) {
        auto* cmp = w.compareLearners(c.compare);
        const QString axis = c.compareAxis;
        if (axis != "episodes" && axis != "generations") {
            std::fprintf(stderr,
                         "samuel-studio: --compare-axis: expected episodes or generations\n");
            return 1;
        }
        cmp->setAxis(axis == "episodes" ? CompareLearnersWindow::Axis::Episodes
                                        : CompareLearnersWindow::Axis::Generations);
        if (!file.isEmpty()) return shoot(cmp, file, delay), QApplication::exec();
    }
    if (!c.sweep.isEmpty()) {
        QString error;
        auto* sw = w.openSweep(c.sweep.last(), &error);
        if (!sw) {
            std::fprintf(stderr, "samuel-studio: --sweep: %s\n", qPrintable(error));
            return 1;
        }
        if (!file.isEmpty()) return shoot(sw, file, delay), QApplication::exec();
    }
    if (!c.transfer.isEmpty()) return openTransferView(w, c);
    return std::nullopt;
}

}  // namespace samuel::app
