// The run on show as one value: its words, its actions, and how each report folds into it.
#include "app/studio/run/run_state.h"

#include <QFileInfo>
#include <algorithm>

#include "app/studio/run/generation_update.h"

namespace samuel::app {

namespace {
using Phase = RunState::Phase;

QString clock(double s) {
    const int t = int(s + 0.5);
    return t >= 3600 ? QString("%1:%2:%3")
                           .arg(t / 3600)
                           .arg(t / 60 % 60, 2, 10, QChar('0'))
                           .arg(t % 60, 2, 10, QChar('0'))
                     : QString("%1:%2").arg(t / 60).arg(t % 60, 2, 10, QChar('0'));
}

QString of(int g, int generations) {
    return QString("%1 / %2").arg(g).arg(generations);
}

// Generations this session has evaluated and reported.
int measured(const RunState& s) {
    return s.generation - s.sessionFirst + 1;
}
}  // namespace

bool isLive(const RunState& s) {
    return s.phase == Phase::Starting || s.phase == Phase::Running || s.phase == Phase::Pausing ||
           s.phase == Phase::Paused;
}

QString statusText(const RunState& s) {
    const int g = s.generation, n = s.generations;
    switch (s.phase) {
        case Phase::Idle:
            return "Ready";
        case Phase::Opening:
            return "Reading the run…";
        case Phase::Starting:
            return g < 0 ? "Starting generation " + of(0, n) + "…"
                         : "Continuing after generation " + of(g, n) + "…";
        case Phase::Running:
            if (measured(s) > 0) return "Generation " + of(g, n);
            return g < 0 ? "Running generation " + of(0, n)
                         : "Continuing after generation " + of(g, n);
        case Phase::Pausing:
            return "Pausing after generation " + of(g + 1, n) + "…";
        case Phase::Paused:
            return g < 0 ? "Paused before generation " + of(0, n)
                         : "Paused after generation " + of(g, n);
        case Phase::Stopped:
            return g < 0 ? "Stopped before generation " + of(0, n)
                         : "Stopped at generation " + of(g, n);
        case Phase::Finished:
            return QString("Finished: %1 generations").arg(n);
        case Phase::Failed:
            return g < 0 ? "Failed before generation " + of(0, n)
                         : "Failed after generation " + of(g, n);
    }
    return {};
}

QString timeText(const RunState& s) {
    if (!isLive(s)) return s.elapsedSeconds > 0 ? "ran " + clock(s.elapsedSeconds) : QString();
    if (measured(s) <= 0)
        return s.elapsedSeconds > 0 ? "elapsed " + clock(s.elapsedSeconds) : QString();
    if (s.phase == Phase::Paused) return "elapsed " + clock(s.elapsedSeconds);
    // This session's pace (waits for the watched episode included, pauses not) times what is
    // left; one measured generation is an estimate too, and is said as one.
    const double left = s.sessionSeconds / measured(s) * std::max(0, s.generations - s.generation);
    return QString("elapsed %1, about %2 left").arg(clock(s.elapsedSeconds), clock(left));
}

QString titleText(const RunState& s, const QString& experimentName) {
    QString t = experimentName;
    if (!s.runDir.isEmpty()) t += " · " + QFileInfo(s.runDir).fileName();
    if (s.readOnly) t += " (read-only)";
    return t;
}

int progressValue(const RunState& s) {
    return s.phase == Phase::Finished ? s.generations + 1 : std::max(0, s.generation + 1);
}

RunActions runActions(const RunState& s, bool seedsOk) {
    RunActions a;
    a.files = !isLive(s) && s.phase != Phase::Opening;
    a.start = a.files && seedsOk;
    a.pause = s.phase == Phase::Running || s.phase == Phase::Starting;
    a.resume = a.step = s.phase == Phase::Paused;
    a.stop = isLive(s);
    a.continueRun = s.phase == Phase::Stopped && !s.runDir.isEmpty();
    return a;
}

namespace runstate {

RunState started(const QString& dir, int generations) {
    RunState s;
    s.phase = Phase::Starting;
    s.generations = generations;
    s.runDir = dir;
    return s;
}

RunState continuing(RunState s, const QString& dir) {
    s.phase = Phase::Starting;
    s.readOnly = false;
    s.runDir = dir;
    s.sessionFirst = s.generation + 1;
    s.sessionSeconds = 0;
    return s;
}

RunState resumed(RunState s, const ResumedRun& r) {
    s.generations = r.experiment.ga.generations;
    s.generation = std::max(s.generation, r.generation - 1);
    s.sessionFirst = r.generation;
    s.sessionSeconds = 0;
    s.elapsedSeconds = r.elapsedSeconds;
    if (s.phase == Phase::Starting) s.phase = r.finished ? Phase::Finished : Phase::Running;
    return s;
}

RunState generationDone(RunState s, const GenerationUpdate& u) {
    s.generation = u.record.generation;
    s.generations = u.generations;
    s.elapsedSeconds = u.elapsedSeconds;
    s.sessionSeconds = u.sessionSeconds;
    if (u.champion.generation >= 0) s.championGeneration = u.champion.generation;
    if (s.phase == Phase::Starting) s.phase = Phase::Running;
    return s;  // paused, pausing, stopped, finished: as chosen, with the numbers it brought
}

RunState pauseAsked(RunState s) {
    if (s.phase == Phase::Running || s.phase == Phase::Starting) s.phase = Phase::Pausing;
    return s;
}

RunState paused(RunState s) {
    if (isLive(s)) s.phase = Phase::Paused;
    return s;
}

RunState running(RunState s) {
    if (s.phase == Phase::Paused || s.phase == Phase::Pausing) s.phase = Phase::Running;
    return s;
}

RunState stopped(RunState s) {
    if (isLive(s)) s.phase = Phase::Stopped;
    return s;
}

RunState finished(RunState s) {
    if (isLive(s) || s.phase == Phase::Stopped) s.phase = Phase::Finished;
    return s;
}

RunState failed(RunState s) {
    if (isLive(s) || s.phase == Phase::Stopped) s.phase = Phase::Failed;
    return s;
}

RunState opened(const QString& dir, int lastGeneration, int generations, bool finished,
                double elapsedSeconds, int championGeneration) {
    RunState s;
    s.phase = finished ? Phase::Finished : Phase::Stopped;
    s.readOnly = true;
    s.generation = lastGeneration;
    s.generations = generations;
    s.sessionFirst = lastGeneration + 1;
    s.elapsedSeconds = elapsedSeconds;
    s.championGeneration = championGeneration;
    s.runDir = dir;
    return s;
}

}  // namespace runstate
}  // namespace samuel::app
