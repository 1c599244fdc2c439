// The learner on a worker thread: start, resume, pause, step, pace, stop, interventions.
#include "app/studio/run/learner_controller.h"

#include <QFileInfo>
#include <QMutex>
#include <QThread>
#include <QWaitCondition>
#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/learn/run/run_directory.h"
#include "core/reference/reference_run.h"
#include "core/resources.h"

namespace samuel::app {

/// The thread that runs the learner. It touches the learner and the run directory only;
/// the GUI reaches it through the request fields below.
class LearnerWorker : public QThread {
    Q_OBJECT
public:
    /// `fresh`: a new run, whose directory is begun (files written, baselines measured) on
    /// this thread before generation 0 rather than on the GUI's.
    LearnerWorker(std::unique_ptr<core::Learner> learner, std::unique_ptr<core::RunDirectory> dir,
                  bool fresh)
        : learner_(std::move(learner)), dir_(std::move(dir)), fresh_(fresh) {}
    /// A resumed run: the worker reads the checkpoint in dir (once), reports resumed(), and
    /// goes on from there.
    LearnerWorker(std::string resumeDir, int threads)
        : fresh_(false), resumeDir_(std::move(resumeDir)), resumeThreads_(threads) {}

    ~LearnerWorker() override { stopAndWait(); }

    void stopAndWait() {
        {
            QMutexLocker lock(&mutex_);
            stop_ = true;
            cancel_ = true;
            wake_.wakeAll();
        }
        wait();
        (void)ran_.load(std::memory_order_acquire);  // run()'s end, as TSan sees it (below)
    }
    void setPaused(bool paused) {
        QMutexLocker lock(&mutex_);
        paused_ = paused;
        stepsLeft_ = -1;
        wake_.wakeAll();
    }
    void stepOne() {
        QMutexLocker lock(&mutex_);
        paused_ = false;
        stepsLeft_ = 1;
        wake_.wakeAll();
    }
    void intervene(const QString& text, const QString& source, const QString& mode) {
        QMutexLocker lock(&mutex_);
        requests_.push_back({text.toStdString(), source.toStdString(), mode.toStdString()});
    }
    void setThreads(int t) {
        QMutexLocker lock(&mutex_);
        threads_ = t;
    }
    void setPaced(bool on) {
        QMutexLocker lock(&mutex_);
        paced_ = on;
        wake_.wakeAll();
    }
    void releasePace() {
        QMutexLocker lock(&mutex_);
        paceReleased_ = true;
        wake_.wakeAll();
    }

signals:
    void generationFinished(const samuel::app::GenerationUpdate& update);
    void pausedChanged(bool paused);
    void failed(const QString& message);
    void resumed(const samuel::app::ResumedRun& run);
    void completed(const QString& championLine);
    void intervened(int generation, const QString& description);

protected:
    void run() override {
        // QThread::wait() orders run()'s end before its return, but inside Qt, where
        // ThreadSanitizer cannot see; this release and the acquire after wait() say it again.
        struct Ran {
            std::atomic<bool>& flag;
            ~Ran() { flag.store(true, std::memory_order_release); }
        } ran{ran_};
        auto t0 = std::chrono::steady_clock::now();
        std::chrono::steady_clock::duration pausedFor{};  // not counted as run time
        std::chrono::steady_clock::duration pacedFor{};   // waiting for the watched episode
        try {
            if (!resumeDir_.empty()) {
                readCheckpoint();
                t0 = std::chrono::steady_clock::now();
            }
            if (fresh_) {
                core::startRun(*dir_, *learner_);
                t0 = std::chrono::steady_clock::now();  // run time, as samuel learn counts it
            }
            while (!learner_->finished()) {
                {
                    // Between generations: apply queued requests, honour pause and stop.
                    QMutexLocker lock(&mutex_);
                    if (paused_) {
                        dir_->flush(*learner_);  // a paused run is saved as it stands
                        emit pausedChanged(true);
                    }
                    const auto pauseStart = std::chrono::steady_clock::now();
                    while (paused_ && !stop_) wake_.wait(&mutex_);
                    pausedFor += std::chrono::steady_clock::now() - pauseStart;
                    if (stop_) return dir_->flush(*learner_);
                    for (const Request& r : requests_) plan(r);
                    requests_.clear();
                    if (threads_) learner_->setThreads(*threads_), threads_.reset();
                }
                const auto rec = learner_->step(&cancel_);
                if (!rec) return dir_->flush(*learner_);  // stopped mid-generation: unchanged
                using Seconds = std::chrono::duration<double>;
                const auto wall = std::chrono::steady_clock::now() - t0 - pausedFor;
                const double elapsed = before_ + Seconds(wall - pacedFor).count();
                dir_->record(*learner_, *rec, elapsed);
                GenerationUpdate u;
                u.record = *rec;
                u.population = learner_->lastSummaries();
                u.champion = learner_->champion();
                u.generations = learner_->experiment().ga.generations;
                u.elapsedSeconds = elapsed;
                u.sessionSeconds = Seconds(wall).count();
                u.operatorTotals = learner_->ledger().totals();
                u.lineage = learner_->ledger().lineage(u.champion.rules.name);
                u.strengths = learner_->ledger().strengths();
                QMutexLocker lock(&mutex_);
                paceReleased_ = false;  // only an episode shown after this update releases
                emit generationFinished(u);
                if (stepsLeft_ > 0 && --stepsLeft_ == 0) paused_ = true;
                // Paced: the next generation waits until the watched episode has been shown;
                // the wait is not run time.
                const auto paceStart = std::chrono::steady_clock::now();
                while (paced_ && !paceReleased_ && !paused_ && !stop_ && !learner_->finished())
                    wake_.wait(&mutex_);
                pacedFor += std::chrono::steady_clock::now() - paceStart;
            }
            const core::TrialSummary fresh = dir_->finish(*learner_);
            // With what summary.json adds: the transfer, and a seed that beats the champion.
            const nlohmann::json summary = core::readJsonFile(dir_->path() / "summary.json");
            emit completed(
                QString::fromStdString(core::RunDirectory::championLine(*learner_, fresh) +
                                       core::RunDirectory::retestLine(
                                           summary.value("champion", nlohmann::json::object()))));
        } catch (const std::exception& e) {
            emit failed(QString::fromStdString(e.what()));
        }
    }

private:
    void readCheckpoint() {
        if (core::isReferenceRun(resumeDir_))
            throw std::runtime_error(
                resumeDir_ +
                " is a reference learner's run: resume it with samuel learn --out DIR --resume, "
                "and show it with File → Compare learners.");
        dir_ = std::make_unique<core::RunDirectory>(resumeDir_, true);
        learner_ =
            std::make_unique<core::Learner>(core::RunDirectory::resume(resumeDir_, resumeThreads_));
        dir_->log("resumed at generation " + std::to_string(learner_->generation()));
        ResumedRun r;
        r.experiment = learner_->experiment();
        r.curve = learner_->curve();
        for (const auto& iv : learner_->interventions())
            r.interventionGenerations.push_back(iv.generation);
        r.generation = learner_->generation();
        r.finished = learner_->finished();
        before_ = core::RunDirectory::loggedElapsed(resumeDir_, r.generation - 1);
        r.elapsedSeconds = before_;
        emit resumed(r);
    }

    std::unique_ptr<core::Learner> learner_;
    std::unique_ptr<core::RunDirectory> dir_;
    const bool fresh_;
    double before_ = 0;  // run time of the sessions before a resume
    const std::string resumeDir_;
    const int resumeThreads_ = 0;
    QMutex mutex_;
    QWaitCondition wake_;
    // guarded by mutex_
    bool paused_ = false;
    bool stop_ = false;
    std::atomic<bool> ran_{false};  // set when run() returns
    int stepsLeft_ = -1;
    bool paced_ = false;
    bool paceReleased_ = false;
    struct Request {
        std::string text, source, mode;
    };
    std::vector<Request> requests_;

    // Between generations, on the worker: resolve the slot, record, then the step applies it.
    void plan(const Request& r) {
        core::Intervention iv;
        iv.generation = learner_->generation();
        iv.mode = r.mode;
        iv.source = r.source;
        iv.text = r.text;
        const auto& pop = learner_->population();
        if (iv.mode == "replace") {
            iv.member = int(pop.size()) - 1;
            for (std::size_t i = 0; i < pop.size(); ++i)
                if (pop[i].breeding.parent == r.source) {
                    iv.member = int(i);
                    break;
                }
        }
        learner_->planIntervention(iv);
        dir_->writeInterventions(*learner_);
        const QString what =
            iv.mode == "add"
                ? QString("%1 (edited) joins generation %2")
                      .arg(QString::fromStdString(iv.source))
                      .arg(iv.generation)
                : QString("%1 (edited) replaces member %2 of generation %3")
                      .arg(QString::fromStdString(iv.source))
                      .arg(QString::fromStdString(pop[std::size_t(iv.member)].rules.name))
                      .arg(iv.generation);
        emit intervened(iv.generation, what);
    }
    std::optional<int> threads_;
    // read by the learner between episodes
    std::atomic<bool> cancel_{false};
};

LearnerController::LearnerController(QObject* parent) : QObject(parent) {
    qRegisterMetaType<GenerationUpdate>();
    qRegisterMetaType<ResumedRun>();
}

LearnerController::~LearnerController() {
    stop();
}

void LearnerController::setState(State s) {
    if (s == state_) return;
    state_ = s;
    emit stateChanged(s);
}

void LearnerController::launch(std::unique_ptr<LearnerWorker> worker) {
    stop();
    worker_ = std::move(worker);
    // Reports already on their way when the run was stopped still arrive (queued events
    // outlive their sender): they are told for what they are, and never move the state of a
    // later session.
    const int id = ++session_;
    auto current = [this, id] { return id == session_ && worker_; };
    connect(worker_.get(), &LearnerWorker::generationFinished, this,
            [this, id, current](GenerationUpdate u) {
                u.session = id;
                if (current() && state_ == State::Paused) setState(State::Running);
                emit generationFinished(u);
            });
    connect(worker_.get(), &LearnerWorker::pausedChanged, this, [this, current](bool p) {
        if (current()) setState(p ? State::Paused : State::Running);
    });
    connect(worker_.get(), &LearnerWorker::failed, this, [this, current](const QString& m) {
        if (current()) setState(State::Idle);
        emit failed(m);
    });
    connect(worker_.get(), &LearnerWorker::completed, this, [this, id](const QString& line) {
        // Finished on disk even when a stop came just after: the run is finished.
        if (id != session_) return;
        setState(State::Finished);
        emit runFinished(line);
    });
    connect(worker_.get(), &LearnerWorker::intervened, this, &LearnerController::intervened);
    connect(worker_.get(), &LearnerWorker::resumed, this, [this, current](const ResumedRun& r) {
        if (current()) emit resumed(r);
    });
    if (threads_) worker_->setThreads(threads_);
    worker_->setPaced(paced_);
    if (startPaused_) worker_->setPaused(true);  // it reports Paused before generation 0
    setState(State::Running);
    worker_->start();
}

bool LearnerController::start(const core::Experiment& experiment, const QString& outDir,
                              QString* error) {
    if (QFileInfo::exists(outDir + "/checkpoint.json")) {
        // The Studio's own advice: it continues runs from the window, not with --resume.
        if (error)
            *error = outDir +
                     ": already holds a run (checkpoint.json): choose another folder (--out), "
                     "or open it (File → Open run, --open DIR) and Run → Continue this run";
        return false;
    }
    try {
        auto dir = std::make_unique<core::RunDirectory>(outDir.toStdString(), false);
        auto learner =
            std::make_unique<core::Learner>(experiment, std::vector<core::RuleSet>{}, threads_);
        runDir_ = outDir;
        launch(std::make_unique<LearnerWorker>(std::move(learner), std::move(dir), true));
        return true;
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
}

bool LearnerController::resumeFrom(const QString& dirPath, QString* error) {
    if (!QFileInfo::exists(dirPath + "/checkpoint.json")) {
        if (error) *error = dirPath + ": no checkpoint.json here (not a run directory)";
        return false;
    }
    // The checkpoint is read on the worker; resumed() or failed() says how that went.
    runDir_ = dirPath;
    launch(std::make_unique<LearnerWorker>(dirPath.toStdString(), threads_));
    return true;
}

bool LearnerController::hasWorker() const {
    return worker_ && worker_->isRunning();
}

void LearnerController::pause() {
    if (worker_ && state_ == State::Running) worker_->setPaused(true);
}

void LearnerController::resume() {
    if (worker_ && state_ == State::Paused) {
        worker_->setPaused(false);
        setState(State::Running);
    }
}

void LearnerController::stepOne() {
    if (worker_ && state_ == State::Paused) {
        worker_->stepOne();
        setState(State::Running);
    }
}

void LearnerController::stop() {
    if (!worker_) return;
    worker_->stopAndWait();
    worker_.reset();
    if (state_ != State::Finished) setState(State::Idle);
}

void LearnerController::intervene(const QString& rulesText, const QString& source,
                                  const QString& mode) {
    if (worker_) worker_->intervene(rulesText, source, mode);
}

void LearnerController::setPaced(bool on) {
    paced_ = on;
    if (worker_) worker_->setPaced(on);
}

void LearnerController::episodeShown() {
    if (worker_) worker_->releasePace();
}

void LearnerController::setThreads(int threads) {
    threads_ = threads;
    if (worker_) worker_->setThreads(threads);
}

}  // namespace samuel::app

#include "learner_controller.moc"
