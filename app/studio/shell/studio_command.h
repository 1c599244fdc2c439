#pragma once
/// samuel-studio's command line as one value: what to open, what to run, what to save. Parsed
/// once (studio_command.cpp), then carried out by one function per mode (studio_modes.cpp).

#include <QString>
#include <QStringList>
#include <optional>

class QCoreApplication;

namespace samuel::app {

/// What the command line asks for.
struct StudioCommand {
    QString experiment;  ///< to open (the positional argument, or --run's)
    bool run = false;    ///< --run: start it at once
    QString out;         ///< --run's directory
    bool exitWhenDone = false, paused = false;
    QString openRun;  ///< --open: a past run, read-only
    bool robot = false, guide = false;
    std::optional<int> threads;
    QString watch, policy;
    QString tab = "population";
    QString rulesFile;           ///< --edit, or a positional *.rules
    std::optional<int> drive;    ///< --edit's test drive, trials
    QStringList compare, sweep;  ///< windows of their own
    QString compareAxis = "episodes";
    QString transfer;  ///< comma-separated profiles
    QString screenshot;
    int screenshotAt = -1, screenshotDelay = 300;
    /// Scripted: nobody is there to close a dialog (--exit-when-done, --screenshot).
    bool scripted() const { return exitWhenDone || !screenshot.isEmpty(); }
};

/// Parses app's arguments. --help and --version are answered (and the process ends) here,
/// with no display needed; a wrong combination returns its exit code after saying why.
std::optional<int> parseStudioCommand(QCoreApplication& app, StudioCommand& out);

}  // namespace samuel::app
