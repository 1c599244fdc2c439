#pragma once
/// Owns the worker thread that runs the learner. The worker emits values only; requests made
/// during a run (pause, step, stop, put an edited rule set into the run) are queued and applied
/// between generations. Stopping or destroying the controller mid-run ends cleanly and keeps the
/// run directory with its last checkpoint.

#include <QObject>
#include <QString>
#include <memory>

#include "app/studio/run/generation_update.h"
#include "core/learn/run/experiment.h"

namespace samuel::app {

class LearnerWorker;

/// The GUI's handle on a learning run. Lives on the GUI thread.
class LearnerController : public QObject {
    Q_OBJECT
public:
    enum class State { Idle, Running, Paused, Finished };
    Q_ENUM(State)

    explicit LearnerController(QObject* parent = nullptr);
    ~LearnerController() override;

    /// Starts a new run writing to outDir. Returns false with a message when it cannot.
    bool start(const core::Experiment& experiment, const QString& outDir, QString* error);
    /// Continues the run in dir from its checkpoint, which the worker reads: resumed() follows
    /// (then the generations), or failed() with what is wrong with the checkpoint. False (and
    /// error) only when dir holds no checkpoint at all.
    bool resumeFrom(const QString& dir, QString* error);

    /// When on, a run started or resumed from now on waits before its first generation, so
    /// it can be stepped from the very start.
    void setStartPaused(bool on) { startPaused_ = on; }
    bool startPaused() const { return startPaused_; }
    /// Pauses after the generation in progress.
    void pause();
    /// Continues a paused run.
    void resume();
    /// Runs exactly one more generation, then pauses.
    void stepOne();
    /// Ends the run between episodes; waits for the worker. The run directory keeps its
    /// last checkpoint, so the run can be resumed later.
    void stop();
    /// Puts an edited rule set into the run before the next generation is evaluated (an
    /// intervention, recorded in the run directory). "replace": it takes the place of
    /// `source`'s offspring in that generation (its elite copy or first child), or of the last
    /// member when `source` left none; "add": it joins as one more member.
    void intervene(const QString& rulesText, const QString& source, const QString& mode);
    /// Worker threads for evaluation (0 = all cores); applies between generations.
    void setThreads(int threads);
    int threads() const { return threads_; }
    /// Paced: after each generation the run waits until episodeShown() (the watched episode
    /// has been played to its end), so a run goes no faster than one can watch it.
    void setPaced(bool on);
    bool paced() const { return paced_; }
    /// The watched episode reached its end: a paced run may go on.
    void episodeShown();

    State state() const { return state_; }
    bool isActive() const { return state_ == State::Running || state_ == State::Paused; }
    QString runDirectory() const { return runDir_; }
    /// True while a worker thread exists (it is gone after stop() or the end of a run).
    bool hasWorker() const;
    /// The run last started or resumed: each start and resume is a new session, and every
    /// generation report carries the session that sent it.
    int session() const { return session_; }

signals:
    /// A generation's report. One may arrive after stop() (it was on its way): its
    /// generation is in the run's files, and its `session` says which run it belongs to.
    void generationFinished(const samuel::app::GenerationUpdate& update);
    void stateChanged(samuel::app::LearnerController::State state);
    void failed(const QString& message);
    /// A resumed run's checkpoint has been read: what the run is and how far it got.
    void resumed(const samuel::app::ResumedRun& run);
    /// The run ended; championLine says how the champion did on fresh trials.
    void runFinished(const QString& championLine);
    /// An intervention was recorded; it applies when `generation` is evaluated.
    void intervened(int generation, const QString& description);

private:
    void launch(std::unique_ptr<LearnerWorker> worker);
    void setState(State s);

    std::unique_ptr<LearnerWorker> worker_;
    State state_ = State::Idle;
    bool startPaused_ = false;
    bool paced_ = false;
    QString runDir_;
    int threads_ = 0;
    int session_ = 0;
};

}  // namespace samuel::app
