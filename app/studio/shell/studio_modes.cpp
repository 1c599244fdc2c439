// samuel-studio's modes: the window prepared, the guide, the editor, the window's own
// arrangement, and a run started or a past one opened, with their screenshots.
#include "app/studio/shell/studio_modes.h"

#include <QAction>
#include <QApplication>
#include <QTabWidget>
#include <QTimer>
#include <cstdio>

#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/test_drive_panel.h"
#include "app/studio/run/learner_controller.h"
#include "app/studio/shell/main_window.h"
#include "app/studio/shell/own_windows.h"
#include "app/studio/shell/user_guide_window.h"

namespace samuel::app {

namespace {
// Saves `what`'s picture once the delay has let it draw, then ends with status 0.
void shootAndQuit(QWidget* what, const QString& file, int delay) {
    QTimer::singleShot(delay, what, [what, file] {
        what->grab().save(file);
        std::fprintf(stderr, "screenshot saved to %s\n", qPrintable(file));
        QApplication::exit(0);
    });
}

// The main window's picture, as a person sees it (the robot panel's window included).
void shootWindow(MainWindow& w, const QString& file) {
    if (file.isEmpty()) return;
    w.snapshot().save(file);
    std::fprintf(stderr, "screenshot saved to %s\n", qPrintable(file));
}
}  // namespace

std::optional<int> prepareWindow(MainWindow& w, const StudioCommand& c) {
    if (c.threads) w.controller()->setThreads(*c.threads);  // else the saved setting
    if (c.run) {
        // Flags win over remembered toggles: a run from the command line starts paused only
        // when asked, and one that exits when done never waits to be watched. The menu shows
        // what holds for this run; the remembered settings stay for the next session.
        auto force = [&w](const char* name, bool on) {
            if (auto* a = w.findChild<QAction*>(name)) {
                const QSignalBlocker quiet(a);
                a->setChecked(on);
            }
        };
        force("startPausedAction", c.paused);
        w.controller()->setStartPaused(c.paused);
        if (c.exitWhenDone) {
            force("pacedAction", false);
            w.controller()->setPaced(false);
        }
    }
    if (!c.experiment.isEmpty() && !w.openExperiment(c.experiment)) return 1;
    return std::nullopt;
}

std::optional<int> openGuide(MainWindow& w, const StudioCommand& c) {
    if (!c.guide) return std::nullopt;
    QWidget* g = UserGuideWindow::showFor(&w);
    if (c.screenshot.isEmpty()) return std::nullopt;
    shootAndQuit(g, c.screenshot, c.screenshotDelay + 700);
    return QApplication::exec();
}

std::optional<int> openEditor(MainWindow& w, const StudioCommand& c) {
    if (c.rulesFile.isEmpty()) return std::nullopt;
    RuleEditorWindow* ed = w.openRuleEditor(c.rulesFile);
    if (!ed) {
        std::fprintf(stderr, "samuel-studio: cannot open %s\n", qPrintable(c.rulesFile));
        return 1;
    }
    if (c.tab == "table") ed->showView(1);
    if (c.drive) {
        if (!ed->testDrive(*c.drive)) {
            std::fprintf(stderr, "samuel-studio: %s has errors; not driven\n",
                         qPrintable(c.rulesFile));
            return 1;
        }
        if (!c.screenshot.isEmpty()) {
            // Once driven: its first failure, two thirds of the way through.
            TestDrivePanel* d = ed->testDrivePanel();
            QObject::connect(d, &TestDrivePanel::finished, ed, [ed, d, file = c.screenshot] {
                int t = 0;
                while (t < int(d->results().size()) &&
                       d->results()[std::size_t(t)].outcome == core::Outcome::Success)
                    ++t;
                d->watchTrial(t < int(d->results().size()) ? t : 0);
                d->showStep(int(d->trace().steps.size()) * 2 / 3);
                shootAndQuit(ed, file, 500);
            });
            return QApplication::exec();
        }
    }
    if (c.screenshot.isEmpty()) return std::nullopt;
    shootAndQuit(ed, c.screenshot, c.screenshotDelay + 500);  // once it is drawn
    return QApplication::exec();
}

std::optional<int> arrangeWindow(MainWindow& w, const StudioCommand& c) {
    if (auto* tabs = w.findChild<QTabWidget*>("populationTabs")) {
        const QStringList names{"population", "instruments", "seeds"};
        if (!names.contains(c.tab) &&
            !(!c.rulesFile.isEmpty() && (c.tab == "text" || c.tab == "table"))) {
            std::fprintf(stderr,
                         "samuel-studio: --tab: expected population, instruments or seeds (text "
                         "or table with --edit)\n");
            return 1;
        }
        tabs->setCurrentIndex(std::max(0, int(names.indexOf(c.tab))));
    }
    if (const auto code = openOwnWindows(w, c)) return code;
    if (!c.policy.isEmpty() && !w.watchPolicyFile(c.policy, true)) {
        std::fprintf(stderr, "samuel-studio: --policy: cannot read %s\n", qPrintable(c.policy));
        return 1;
    }
    if (!c.watch.isEmpty() && !w.watch(c.watch)) {
        std::fprintf(stderr, "samuel-studio: --watch: unknown '%s'\n", qPrintable(c.watch));
        return 1;
    }
    return std::nullopt;
}

std::optional<int> runOrOpen(MainWindow& w, const StudioCommand& c) {
    const QString shot = c.screenshot;
    const int at = c.screenshotAt, wait = c.screenshotDelay;
    QObject::connect(w.controller(), &LearnerController::generationFinished, &w,
                     [&w, shot, at, wait](const GenerationUpdate& u) {
                         // Let the chart's batched redraw and the player catch up first.
                         if (u.record.generation == at)
                             QTimer::singleShot(wait, &w, [&w, shot] { shootWindow(w, shot); });
                     });
    QObject::connect(w.controller(), &LearnerController::runFinished, &w,
                     [&w, shot, at, exit = c.exitWhenDone] {
                         if (at < 0) shootWindow(w, shot);
                         // At once: the picture was taken synchronously.
                         if (exit) QTimer::singleShot(0, qApp, &QApplication::quit);
                     });
    QObject::connect(w.controller(), &LearnerController::failed, &w,
                     [exit = c.exitWhenDone](const QString& m) {
                         std::fprintf(stderr, "samuel-studio: %s\n", qPrintable(m));
                         if (exit) QApplication::exit(1);
                     });
    if (c.run && !w.startRun(c.out)) return 1;
    auto shootThenQuit = [&w, shot, wait] {
        QTimer::singleShot(800 + wait, &w, [&w, shot] {
            shootWindow(w, shot);
            QApplication::quit();
        });
    };
    if (!c.openRun.isEmpty()) {
        if (!shot.isEmpty() && c.transfer.isEmpty())
            QObject::connect(&w, &MainWindow::runShown, &w, shootThenQuit);
        QObject::connect(&w, &MainWindow::runOpenFailed, &w, [](const QString& why) {
            std::fprintf(stderr, "samuel-studio: --open: %s\n", qPrintable(why));
            QApplication::exit(1);
        });
        if (!w.openRun(c.openRun, false, true)) return 1;
    } else if (!c.run && !shot.isEmpty() && at < 0 && c.transfer.isEmpty()) {
        shootThenQuit();  // nothing to wait for but drawing (and the seeds' measurements)
    }
    return std::nullopt;
}

}  // namespace samuel::app
