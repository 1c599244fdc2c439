#pragma once
/// Where the run on show stands, as one value. The main window keeps one RunState and its
/// status bar, run actions, progress, title and the robot panel's champion are drawn from it
/// alone; every report (a generation, a pause, a stop, the end, a run read from its files) is
/// folded into it by the functions below, so a report that arrives late changes the numbers
/// but never the phase a person chose.

#include <QString>

namespace samuel::app {

struct GenerationUpdate;
struct ResumedRun;

/// The run on show: what it is doing and how far it got.
struct RunState {
    enum class Phase {
        Idle,      ///< an experiment, no run on show
        Opening,   ///< a past run's files are being read
        Starting,  ///< a run begins (baselines, or the checkpoint of a resumed run)
        Running,
        Pausing,  ///< asked to pause: it does after the generation in progress
        Paused,
        Stopped,   ///< not running and not finished: Continue goes on with it
        Finished,  ///< all its generations run
        Failed,    ///< ended with an error
    };
    Phase phase = Phase::Idle;
    bool readOnly = false;      ///< opened from its files, not run in this session
    int generation = -1;        ///< the last evaluated generation (-1: none yet)
    int generations = 0;        ///< of the run (or the experiment, when none runs)
    int sessionFirst = 0;       ///< the first generation this session evaluates (time left)
    double elapsedSeconds = 0;  ///< run time, earlier sessions included
    double sessionSeconds = 0;  ///< this session's time to the last generation, waits included
    int championGeneration = -1;
    QString runDir;

    bool operator==(const RunState&) const = default;
};

/// True while the learner owns the run (starting, running, pausing or paused).
bool isLive(const RunState& s);
/// The status bar's words: "Generation 12 / 50", "Paused after generation 12 / 50",
/// "Stopped at generation 20 / 50", "Finished: 50 generations", …
QString statusText(const RunState& s);
/// The time beside it: "elapsed 0:12, about 1:03 left" while it runs (the pace of the
/// generations this session measured), "ran 0:12" once it does not.
QString timeText(const RunState& s);
/// The window title's part before the application name.
QString titleText(const RunState& s, const QString& experimentName);
/// The progress bar's value, of generations + 1.
int progressValue(const RunState& s);

/// What the run's actions may do in s.
struct RunActions {
    bool start = false, pause = false, resume = false, step = false, stop = false;
    bool continueRun = false;  ///< Run → Continue this run
    bool files = false;        ///< open, new, settings, seeds, recent: not while a run is live
    bool operator==(const RunActions&) const = default;
};
/// `seedsOk`: the experiment's seeds have no errors (Start needs them).
RunActions runActions(const RunState& s, bool seedsOk);

namespace runstate {
/// A new run into dir.
RunState started(const QString& dir, int generations);
/// A stopped or opened run in dir going on from its checkpoint: what is on show stays.
RunState continuing(RunState s, const QString& dir);
/// The checkpoint is read: the run goes on at r.generation (or is finished already).
RunState resumed(RunState s, const ResumedRun& r);
/// A generation's report, wherever it arrives: numbers change, a chosen phase stays.
RunState generationDone(RunState s, const GenerationUpdate& u);
RunState pauseAsked(RunState s);
RunState paused(RunState s);
RunState running(RunState s);
/// The learner let go of the run (a stop, or its thread ended).
RunState stopped(RunState s);
RunState finished(RunState s);
RunState failed(RunState s);
/// A past run read from its files.
RunState opened(const QString& dir, int lastGeneration, int generations, bool finished,
                double elapsedSeconds, int championGeneration);
}  // namespace runstate

}  // namespace samuel::app
