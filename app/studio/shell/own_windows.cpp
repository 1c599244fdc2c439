// --compare, --sweep and --transfer: windows of their own, and their screenshots.
#include "app/studio/shell/own_windows.h"

#include <QApplication>
#include <QCommandLineParser>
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
std::optional<int> openTransferView(MainWindow& w, const QCommandLineParser& cli) {
    const QStringList profiles = cli.value("transfer").split(',', Qt::SkipEmptyParts);
    const QString file = cli.value("screenshot");
    const int delay = cli.value("screenshot-delay").toInt() + 500;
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
    if (cli.isSet("open"))
        QObject::connect(&w, &MainWindow::runShown, &w, open, Qt::SingleShotConnection);
    else
        QTimer::singleShot(0, &w, open);
    return std::nullopt;
}

}  // namespace

std::optional<int> openOwnWindows(MainWindow& w, const QCommandLineParser& cli) {
    const QString file = cli.value("screenshot");
    const int delay = cli.value("screenshot-delay").toInt() + 500;
    if (cli.isSet("compare")) {
        auto* cmp = w.compareLearners(cli.values("compare"));
        const QString axis = cli.value("compare-axis").toLower();
        if (axis != "episodes" && axis != "generations") {
            std::fprintf(stderr,
                         "samuel-studio: --compare-axis: expected episodes or generations\n");
            return 1;
        }
        cmp->setAxis(axis == "episodes" ? CompareLearnersWindow::Axis::Episodes
                                        : CompareLearnersWindow::Axis::Generations);
        if (!file.isEmpty()) return shoot(cmp, file, delay), QApplication::exec();
    }
    if (cli.isSet("sweep")) {
        QString error;
        auto* sw = w.openSweep(cli.value("sweep"), &error);
        if (!sw) {
            std::fprintf(stderr, "samuel-studio: --sweep: %s\n", qPrintable(error));
            return 1;
        }
        if (!file.isEmpty()) return shoot(sw, file, delay), QApplication::exec();
    }
    if (cli.isSet("transfer")) return openTransferView(w, cli);
    return std::nullopt;
}

}  // namespace samuel::app
