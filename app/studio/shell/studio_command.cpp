// samuel-studio's options, parsed into a StudioCommand.
#include "app/studio/shell/studio_command.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <cstdio>

namespace samuel::app {

namespace {
using Opt = QCommandLineOption;

// The options as --help lists them (the order and the words are the interface).
QList<Opt> options() {
    return {
        Opt("run", "Start a run of EXPERIMENT at once.", "experiment"),
        Opt("out", "Run directory for --run.", "dir"),
        Opt("exit-when-done",
            "Quit when the run finishes; the run never waits for a person (no start paused, no "
            "waiting for the watched episode)."),
        Opt("paused",
            "With --run: wait before generation 0 (Run → Start paused for this run; the "
            "remembered setting does not apply to --run)."),
        Opt("open", "Show a past run directory, read-only (with --screenshot: save and exit).",
            "dir"),
        Opt("robot", "Show the robot connection panel."),
        Opt("guide", "Open the user guide (with --screenshot: save its window and exit)."),
        Opt("threads", "Worker threads (0 = all cores).", "n", "0"),
        Opt("watch",
            "What the room view shows: champion, best, baseline:gap or baseline:side-aware.",
            "what"),
        Opt("screenshot",
            "Save a screenshot of the window to FILE (at --screenshot-at, or when the run ends).",
            "file"),
        Opt("screenshot-at", "Generation after which --screenshot is taken.", "generation", "-1"),
        Opt("screenshot-delay", "Milliseconds to wait after --screenshot-at.", "ms", "300"),
        Opt("tab",
            "The tab beside the chart: population, instruments or seeds; with --edit, the "
            "editor's view: text or table.",
            "name", "population"),
        Opt("edit",
            "Open a rule-set file in the editor (with --screenshot: save the editor's window "
            "and exit).",
            "rules"),
        Opt("drive",
            "With --edit: test-drive the rule set on N test trials (with --screenshot: once "
            "done, watching its first failure).",
            "n"),
        Opt("policy", "Watch a reference learner's policy file in the room view.", "file"),
        Opt("compare",
            "Open Compare learners with this run directory (repeat for more; with "
            "--screenshot: save that window and exit).",
            "dir"),
        Opt("compare-axis", "Compare learners' x axis: episodes or generations.", "axis",
            "episodes"),
        Opt("sweep", "Open a sweep directory (as --compare).", "dir"),
        Opt("transfer",
            "Open the transfer view on the champion (of --open's run) and measure it under "
            "these comma-separated profiles (with --screenshot: save that window once "
            "measured and exit).",
            "profiles"),
    };
}

// Says why, and the exit code for a command line that cannot be carried out.
int refuse(const char* why) {
    std::fprintf(stderr, "samuel-studio: %s\n", why);
    return 2;
}
}  // namespace

std::optional<int> parseStudioCommand(QCoreApplication& app, StudioCommand& c) {
    QCommandLineParser cli;
    cli.setApplicationDescription(
        "Samuel Studio: learn robot behaviours with SAMUEL's genetic algorithm");
    cli.addHelpOption();
    cli.addVersionOption();
    cli.addPositionalArgument("experiment", "Experiment file to open");
    cli.addOptions(options());
    cli.process(app);  // --help and --version end here
    if (cli.isSet("paused") && cli.isSet("exit-when-done"))
        return refuse("--paused waits for a person; --exit-when-done never does: choose one");
    if (cli.isSet("open") && cli.isSet("run"))
        return refuse("--open shows a past run, --run starts one: choose one");
    c.run = cli.isSet("run");
    c.out = cli.value("out");
    c.exitWhenDone = cli.isSet("exit-when-done");
    c.paused = cli.isSet("paused");
    c.openRun = cli.value("open");
    c.robot = cli.isSet("robot");
    c.guide = cli.isSet("guide");
    if (cli.isSet("threads")) c.threads = cli.value("threads").toInt();  // else the saved one
    c.watch = cli.value("watch");
    c.policy = cli.value("policy");
    c.tab = cli.value("tab").toLower();
    // A .rules argument opens the editor on it; anything else is an experiment.
    QString positional = cli.positionalArguments().value(0);
    c.rulesFile = cli.value("edit");
    if (c.rulesFile.isEmpty() && positional.endsWith(".rules"))
        c.rulesFile = positional, positional.clear();
    c.experiment = c.run ? cli.value("run") : positional;
    if (cli.isSet("drive") && !c.rulesFile.isEmpty()) {
        bool ok = false;
        c.drive = cli.value("drive").toInt(&ok);
        if (!ok || *c.drive < 1) {
            std::fprintf(stderr, "samuel-studio: --drive: expected a number of trials >= 1\n");
            return 1;
        }
    }
    c.compare = cli.values("compare");
    c.sweep = cli.values("sweep");
    c.compareAxis = cli.value("compare-axis").toLower();
    c.transfer = cli.value("transfer");
    c.screenshot = cli.value("screenshot");
    c.screenshotAt = cli.value("screenshot-at").toInt();
    c.screenshotDelay = cli.value("screenshot-delay").toInt();
    return std::nullopt;
}

}  // namespace samuel::app
