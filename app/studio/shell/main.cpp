// samuel-studio: the desktop application.
//   samuel-studio [EXPERIMENT] [--run EXPERIMENT] [--out DIR] [--exit-when-done] [--paused]
//                 [--open RUNDIR]
//                 [--threads N] [--watch WHAT] [--tab population|instruments|seeds|text|table]
//                 [--screenshot FILE [--screenshot-at GEN [--screenshot-delay MS]]]
//                 [--edit FILE.rules [--drive N] | FILE.rules]
#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QScreen>
#include <QTabWidget>
#include <QTimer>
#include <cstdio>
#include <memory>
#include <string>

#include "app/studio/common/notice.h"
#include "app/studio/edit/rule_editor_window.h"
#include "app/studio/edit/test_drive_panel.h"
#include "app/studio/run/learning_curve_chart.h"
#include "app/studio/shell/main_window.h"
#include "app/studio/shell/own_windows.h"
#include "app/studio/shell/user_guide_window.h"
#include "core/allocator.h"

namespace {
// --help and --version need no display: answered before the GUI application exists.
bool asksForUsage(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--help" || a == "-h" || a == "-?" || a == "--help-all" || a == "--version" ||
            a == "-v")
            return true;
    }
    return false;
}
}  // namespace

int main(int argc, char** argv) {
    samuel::core::keepFreedMemory();  // before any thread: episodes reuse freed pages
    std::unique_ptr<QCoreApplication> usageApp;
    if (asksForUsage(argc, argv)) usageApp = std::make_unique<QCoreApplication>(argc, argv);
    std::unique_ptr<QApplication> guiApp;
    if (!usageApp) guiApp = std::make_unique<QApplication>(argc, argv);
    QCoreApplication& app = usageApp ? *usageApp : *guiApp;
    QApplication::setApplicationName("samuel-studio");
    QApplication::setOrganizationName("SamuelStudio");
    QApplication::setApplicationDisplayName("Samuel Studio");
    // The desktop entry's name, so a desktop matches the window to its entry and icon.
    QGuiApplication::setDesktopFileName("org.samuelstudio.Studio");
    if (guiApp) QApplication::setWindowIcon(QIcon::fromTheme("org.samuelstudio.Studio"));

    QCommandLineParser cli;
    cli.setApplicationDescription(
        "Samuel Studio: learn robot behaviours with SAMUEL's genetic algorithm");
    cli.addHelpOption();
    cli.addVersionOption();
    QCoreApplication::setApplicationVersion(SAMUEL_VERSION);
    cli.addPositionalArgument("experiment", "Experiment file to open");
    QCommandLineOption run("run", "Start a run of EXPERIMENT at once.", "experiment");
    QCommandLineOption out("out", "Run directory for --run.", "dir");
    QCommandLineOption exitWhenDone(
        "exit-when-done",
        "Quit when the run finishes; the run never waits for a person (no start paused, no "
        "waiting for the watched episode).");
    QCommandLineOption paused("paused",
                              "With --run: wait before generation 0 (Run → Start paused for "
                              "this run; the remembered setting does not apply to --run).");
    QCommandLineOption robot("robot", "Show the robot connection panel.");
    QCommandLineOption guide("guide",
                             "Open the user guide (with --screenshot: save its window and exit).");
    QCommandLineOption openRun(
        "open", "Show a past run directory, read-only (with --screenshot: save and exit).", "dir");
    QCommandLineOption threads("threads", "Worker threads (0 = all cores).", "n", "0");
    QCommandLineOption shot(
        "screenshot",
        "Save a screenshot of the window to FILE (at --screenshot-at, or when the run ends).",
        "file");
    QCommandLineOption shotAt("screenshot-at", "Generation after which --screenshot is taken.",
                              "generation", "-1");
    QCommandLineOption shotDelay("screenshot-delay", "Milliseconds to wait after --screenshot-at.",
                                 "ms", "300");
    QCommandLineOption watch(
        "watch", "What the room view shows: champion, best, baseline:gap or baseline:side-aware.",
        "what");
    QCommandLineOption tab(
        "tab",
        "The tab beside the chart: population, instruments or seeds; with --edit, "
        "the editor's view: text or table.",
        "name", "population");
    QCommandLineOption edit("edit",
                            "Open a rule-set file in the editor (with --screenshot: "
                            "save the editor's window and exit).",
                            "rules");
    QCommandLineOption drive("drive",
                             "With --edit: test-drive the rule set on N test trials (with "
                             "--screenshot: once done, watching its first failure).",
                             "n");
    QCommandLineOption policy("policy", "Watch a reference learner's policy file in the room view.",
                              "file");
    QCommandLineOption compare("compare",
                               "Open Compare learners with this run directory (repeat for more; "
                               "with --screenshot: save that window and exit).",
                               "dir");
    QCommandLineOption sweep("sweep", "Open a sweep directory (as --compare).", "dir");
    QCommandLineOption transfer("transfer",
                                "Open the transfer view on the champion (of --open's run) and "
                                "measure it under these comma-separated profiles (with "
                                "--screenshot: save that window once measured and exit).",
                                "profiles");
    QCommandLineOption compareAxis(
        "compare-axis", "Compare learners' x axis: episodes or generations.", "axis", "episodes");
    cli.addOptions({run,     out,    exitWhenDone, paused,      openRun,   robot,   guide,
                    threads, watch,  shot,         shotAt,      shotDelay, tab,     edit,
                    drive,   policy, compare,      compareAxis, sweep,     transfer});
    cli.process(app);
    if (cli.isSet(paused) && cli.isSet(exitWhenDone)) {
        std::fprintf(stderr,
                     "samuel-studio: --paused waits for a person; --exit-when-done "
                     "never does: choose one\n");
        return 2;
    }
    if (cli.isSet(openRun) && cli.isSet(run)) {
        std::fprintf(stderr,
                     "samuel-studio: --open shows a past run, --run starts one: choose "
                     "one\n");
        return 2;
    }

    // Nobody is there to close a dialog: problems go to stderr with exit status 1.
    samuel::app::setScripted(cli.isSet(exitWhenDone) || cli.isSet(shot));
    samuel::app::MainWindow w;
    if (cli.isSet(threads))
        w.controller()->setThreads(cli.value(threads).toInt());  // else the saved setting
    if (cli.isSet(run)) {
        // Flags win over remembered toggles: a run from the command line starts paused only
        // when asked, and one that exits when done never waits to be watched. The menu shows
        // what holds for this run; the remembered settings stay for the next session.
        auto force = [&w](const char* name, bool on) {
            if (auto* a = w.findChild<QAction*>(name)) {
                const QSignalBlocker quiet(a);
                a->setChecked(on);
            }
        };
        force("startPausedAction", cli.isSet(paused));
        w.controller()->setStartPaused(cli.isSet(paused));
        if (cli.isSet(exitWhenDone)) {
            force("pacedAction", false);
            w.controller()->setPaced(false);
        }
    }
    // A .rules argument opens the editor on it; anything else is an experiment.
    QString positional = cli.positionalArguments().value(0);
    QString rulesFile = cli.value(edit);
    if (rulesFile.isEmpty() && positional.endsWith(".rules"))
        rulesFile = positional, positional.clear();
    const QString experiment = cli.isSet(run) ? cli.value(run) : positional;
    if (!experiment.isEmpty() && !w.openExperiment(experiment)) return 1;
    w.show();
    if (cli.isSet(robot)) w.showRobotPanel();
    if (cli.isSet(guide)) {
        QWidget* g = samuel::app::UserGuideWindow::showFor(&w);
        if (const QString file = cli.value(shot); !file.isEmpty()) {
            QTimer::singleShot(cli.value(shotDelay).toInt() + 700, g, [g, file] {
                g->grab().save(file);
                std::fprintf(stderr, "screenshot saved to %s\n", qPrintable(file));
                QApplication::exit(0);
            });
            return app.exec();
        }
    }
    if (!rulesFile.isEmpty()) {
        samuel::app::RuleEditorWindow* ed = w.openRuleEditor(rulesFile);
        if (!ed) {
            std::fprintf(stderr, "samuel-studio: cannot open %s\n", qPrintable(rulesFile));
            return 1;
        }
        if (cli.value(tab).toLower() == "table") ed->showView(1);
        const QString file = cli.value(shot);
        auto grab = [ed, file] {
            ed->grab().save(file);
            std::fprintf(stderr, "screenshot saved to %s\n", qPrintable(file));
            QApplication::exit(0);
        };
        if (cli.isSet(drive)) {
            bool ok = false;
            const int n = cli.value(drive).toInt(&ok);
            if (!ok || n < 1) {
                std::fprintf(stderr, "samuel-studio: --drive: expected a number of trials >= 1\n");
                return 1;
            }
            if (!ed->testDrive(n)) {
                std::fprintf(stderr, "samuel-studio: %s has errors; not driven\n",
                             qPrintable(rulesFile));
                return 1;
            }
            if (!file.isEmpty()) {
                samuel::app::TestDrivePanel* d = ed->testDrivePanel();
                QObject::connect(d, &samuel::app::TestDrivePanel::finished, ed, [ed, d, grab] {
                    int t = 0;
                    while (t < int(d->results().size()) &&
                           d->results()[std::size_t(t)].outcome == samuel::core::Outcome::Success)
                        ++t;
                    d->watchTrial(t < int(d->results().size()) ? t : 0);
                    d->showStep(int(d->trace().steps.size()) * 2 / 3);
                    QTimer::singleShot(500, ed, grab);
                });
                return app.exec();
            }
        }
        if (!file.isEmpty()) {
            // The editor's own screenshot, once it is drawn; then exit.
            QTimer::singleShot(cli.value(shotDelay).toInt() + 500, ed, grab);
            return app.exec();
        }
    }
    if (auto* tabs = w.findChild<QTabWidget*>("populationTabs")) {
        const QString name = cli.value(tab).toLower();
        const QStringList names{"population", "instruments", "seeds"};
        if (!names.contains(name) &&
            !(!rulesFile.isEmpty() && (name == "text" || name == "table"))) {
            std::fprintf(stderr,
                         "samuel-studio: --tab: expected population, instruments or seeds (text "
                         "or table with --edit)\n");
            return 1;
        }
        tabs->setCurrentIndex(std::max(0, int(names.indexOf(name))));
    }
    if (const auto code = samuel::app::openOwnWindows(w, cli)) return *code;
    if (cli.isSet(policy) && !w.watchPolicyFile(cli.value(policy), true)) {
        std::fprintf(stderr, "samuel-studio: --policy: cannot read %s\n",
                     qPrintable(cli.value(policy)));
        return 1;
    }
    if (cli.isSet(watch) && !w.watch(cli.value(watch))) {
        std::fprintf(stderr, "samuel-studio: --watch: unknown '%s'\n",
                     qPrintable(cli.value(watch)));
        return 1;
    }

    const QString shotFile = cli.value(shot);
    const int shotGen = cli.value(shotAt).toInt();
    const int shotWait = cli.value(shotDelay).toInt();
    auto takeShot = [&w, shotFile]() {
        if (shotFile.isEmpty()) return;
        w.snapshot().save(shotFile);
        std::fprintf(stderr, "screenshot saved to %s\n", qPrintable(shotFile));
    };
    QObject::connect(w.controller(), &samuel::app::LearnerController::generationFinished, &w,
                     [&, shotGen, shotWait](const samuel::app::GenerationUpdate& u) {
                         if (u.record.generation == shotGen) {
                             // Let the chart's batched redraw and the player catch up first.
                             QTimer::singleShot(shotWait, &w, takeShot);
                         }
                     });
    QObject::connect(w.controller(), &samuel::app::LearnerController::runFinished, &w, [&] {
        if (shotGen < 0) takeShot();
        // Quit at once: takeShot() has already grabbed the window synchronously.
        if (cli.isSet(exitWhenDone)) QTimer::singleShot(0, &app, &QApplication::quit);
    });
    QObject::connect(w.controller(), &samuel::app::LearnerController::failed, &w,
                     [&](const QString& m) {
                         std::fprintf(stderr, "samuel-studio: %s\n", qPrintable(m));
                         if (cli.isSet(exitWhenDone)) QApplication::exit(1);
                     });
    if (cli.isSet(run) && !w.startRun(cli.value(out))) return 1;
    if (cli.isSet(openRun)) {
        if (!shotFile.isEmpty() && !cli.isSet(transfer))
            QObject::connect(&w, &samuel::app::MainWindow::runShown, &w, [&] {
                QTimer::singleShot(800 + shotWait, &w, [&] {
                    takeShot();
                    QApplication::quit();
                });
            });
        QObject::connect(&w, &samuel::app::MainWindow::runOpenFailed, &w, [](const QString& why) {
            std::fprintf(stderr, "samuel-studio: --open: %s\n", qPrintable(why));
            QApplication::exit(1);
        });
        if (!w.openRun(cli.value(openRun), false, true)) return 1;
    } else if (!cli.isSet(run) && !shotFile.isEmpty() && shotGen < 0 && !cli.isSet(transfer))
        // Nothing to wait for but drawing (and the seeds' measurements): shoot, then exit.
        QTimer::singleShot(800 + shotWait, &w, [&] {
            takeShot();
            QApplication::quit();
        });
    return app.exec();
}
