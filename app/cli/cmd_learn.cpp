// samuel learn: an experiment headless into a run directory (either learner), and resume.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "core/learn/run/run_directory.h"
#include "core/parallel.h"
#include "core/reference/reference_run.h"
#include "core/rules/rule_text.h"

#ifdef SAMUEL_HAVE_MPI
#include "app/cli/mpi_job.h"
#endif

namespace samuel::app::cli {

namespace {
std::string clock(double s) {
    char buf[32];
    const int t = static_cast<int>(s + 0.5);
    if (t >= 3600)
        std::snprintf(buf, sizeof buf, "%d:%02d:%02d", t / 3600, t / 60 % 60, t % 60);
    else
        std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
    return buf;
}
struct Opts {
    std::string experiment;
    std::string out;
    std::vector<std::string> seeds;
    std::optional<std::uint64_t> seed;
    int threads = 0;
    std::optional<int> generations;
    bool resume = false;
    bool quiet = false;
    std::string interventions;
    double saveEvery = 1.0;
    bool mpi = false;
};

// Whether any rank of the job was interrupted (all call it, between the same generations).
bool anyRankInterrupted(core::ProcessGroup& group, bool mine) {
    for (const std::string& flag : group.allGather(mine ? "1" : "0"))
        if (flag == "1") return true;
    return false;
}

// The generation loop both learners share: start (or log the resume), step, record, finish;
// on Ctrl-C, save and say how to go on.
template <class L, class Start, class Record, class Finish, class Flush>
int runLoop(L& learner, core::RunDirectory& dir, const Opts& o, int last, Start start,
            Record record, Finish finish, Flush flush) {
    using namespace core;
    // Ctrl-C (or SIGTERM) stops the run between or within generations; what is done is saved.
    std::atomic<bool>& interrupted = catchInterrupts();
    // Across ranks every rank must stop at the same place, so they agree between generations
    // rather than each stopping within one.
    ProcessGroup* group = processGroup();
    const std::atomic<bool>* cancel = group ? nullptr : &interrupted;
    // A resumed run counts its time on from what the log says it had taken.
    const double before =
        o.resume ? RunDirectory::loggedElapsed(o.out, learner.generation() - 1) : 0.0;
    if (o.resume) {
        dir.log("resumed at generation " + std::to_string(learner.generation()));
        // A kill between the checkpoint and the files written after it (curve, champion) left
        // those a generation behind, with nothing left to run when it was the last: write them
        // again from the checkpoint.
        if (!learner.curve().empty()) record(learner.curve().back(), before);
    } else {
        const auto baselines = start();
        if (!o.quiet) {
            std::string line = "baselines on the Figure-2 test trials:";
            for (const auto& b : baselines)
                line += "  " + b.name + " " + percent(b.summary.successRate());
            std::cerr << line << "\n";
        }
    }
    const auto t0 = std::chrono::steady_clock::now();
    const int first = learner.generation();
    double lastPoint = -1;
    for (const auto& r : learner.curve())
        if (r.checkpoint) lastPoint = r.test200SuccessRate;
    while (!learner.finished()) {
        const bool stop = group && anyRankInterrupted(*group, interrupted.load());
        const auto rec = stop ? std::nullopt : learner.step(cancel);
        if (!rec) {
            flush();
            dir.log("interrupted before generation " + std::to_string(learner.generation()));
            if (dir.writes())
                std::cerr << "interrupted: generations up to " << learner.generation() - 1
                          << " are saved; go on with samuel learn --out " << o.out << " --resume\n";
            return 130;
        }
        const double session =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double elapsed = before + session;
        record(*rec, elapsed);
        if (rec->checkpoint) lastPoint = rec->test200SuccessRate;
        if (!o.quiet) {
            const int done = rec->generation - first + 1;
            const double left = session / done * (last - rec->generation);
            char line[256];
            std::snprintf(
                line, sizeof line,
                "gen %3d/%d  best %.3f  mean %.3f  rules %5.1f  fig2 %s  elapsed %s  left %s",
                rec->generation, last, rec->bestFitness, rec->meanFitness, rec->meanRules,
                lastPoint < 0 ? "  -  "
                              : (std::to_string(int(100 * lastPoint + 0.5)) + " %").c_str(),
                clock(elapsed).c_str(), clock(left).c_str());
            std::cerr << line << "\n";
            // What run.log says when the watched curve has fallen below where it began.
            const std::string below = RunDirectory::belowStartLine(
                learner.curve(), learner.experiment().protocol.finalTrials);
            if (rec->checkpoint && !below.empty()) std::cerr << "  " << below << "\n";
        }
    }
    const std::string line = finish();
    if (dir.writes()) std::cout << line << "\n";
    return 0;
}

// One run of either learner into o.out (a new one, or resumed).
int learn(const Opts& o) {
    using namespace core;
    // The other ranks of a --mpi job compute every step with rank 0 and write nothing.
    const ProcessGroup* group = processGroup();
    RunDirectory dir =
        group && group->rank() != 0 ? RunDirectory::readOnly(o.out) : RunDirectory(o.out, o.resume);
    dir.setSaveInterval(o.saveEvery);
    if (o.resume && !o.interventions.empty())
        throw std::runtime_error(
            "--interventions replays into a new run; a resumed run keeps its own");
    std::optional<Experiment> e;
    if (!o.resume) {
        if (o.experiment.empty())
            throw std::runtime_error("--experiment is required (or --resume)");
        e = loadExperiment(o.experiment);
        if (o.seed) e->masterSeed = *o.seed;
        if (o.generations) {
            if (e->learner == LearnerKind::CmaesMlp)
                e->reference.generations = *o.generations;
            else
                e->ga.generations = *o.generations;
        }
        if (!o.seeds.empty()) e->seedFiles = o.seeds, e->seedWeights.clear();
    }
    const bool reference = o.resume ? isReferenceRun(o.out) : e->learner == LearnerKind::CmaesMlp;
    if (reference) {
        if (!o.interventions.empty())
            throw std::runtime_error("--interventions needs a SAMUEL run, not a reference one");
        auto learner = o.resume ? resumeReferenceRun(o.out, o.threads)
                                : ReferenceLearner(std::move(*e), o.threads);
        return runLoop(
            learner, dir, o, learner.lastGeneration(),
            [&] { return startReferenceRun(dir, learner); },
            [&](const GenerationRecord& r, double t) { recordReferenceRun(dir, learner, r, t); },
            [&] {
                const TrialSummary fresh = finishReferenceRun(dir, learner);
                return referenceChampionLine(learner, fresh) + " -> " +
                       (dir.path() / "champion.policy.json").string();
            },
            [] {});  // a reference run writes every generation
    }
    std::optional<Learner> learner;
    if (o.resume) {
        learner.emplace(RunDirectory::resume(o.out, o.threads));
    } else {
        learner.emplace(std::move(*e), std::vector<RuleSet>{}, o.threads);
        if (!o.interventions.empty())
            for (Intervention& iv : loadInterventions(o.interventions))
                learner->planIntervention(std::move(iv));
    }
    return runLoop(
        *learner, dir, o, learner->experiment().ga.generations,
        [&] { return startRun(dir, *learner); },
        [&](const GenerationRecord& r, double t) { dir.record(*learner, r, t); },
        [&] {
            const TrialSummary fresh = dir.finish(*learner);
            return RunDirectory::championLine(*learner, fresh) + " -> " +
                   (dir.path() / "champion.rules").string();
        },
        [&] { dir.flush(*learner); });
}

#ifdef SAMUEL_HAVE_MPI
// learn() across the ranks mpirun or srun started: each generation's trials spread over
// them; an error on any rank ends the job.
int learnAcrossRanks(Opts o) {
    MpiSession mpi;
    const auto group = worldGroup(mpi);
    core::joinProcessGroup(group.get());
    if (mpi.rank() != 0) o.quiet = true;
    try {
        const int code = learn(o);
        core::joinProcessGroup(nullptr);
        return code;
    } catch (const std::exception& e) {
        std::cerr << "samuel learn --mpi (rank " << mpi.rank() << "): " << e.what() << "\n";
        mpi.abort(1);
    } catch (...) {  // whatever it is, the other ranks must not wait for this one
        std::cerr << "samuel learn --mpi (rank " << mpi.rank() << "): unknown error\n";
        mpi.abort(1);
    }
}
#endif

}  // namespace

Action addLearn(CLI::App& app) {
    auto* cmd = app.add_subcommand("learn", "Run an experiment headless and write a run directory");
    auto o = std::make_shared<Opts>();
    cmd->add_option("--experiment", o->experiment, "Experiment file (*.experiment.json)");
    cmd->add_option("--out", o->out, "Run directory")->required();
    cmd->add_option("--seeds", o->seeds, "Seed rule files (replace the experiment's)");
    cmd->add_option("--seed", o->seed, "Master seed (overrides the experiment's)");
    cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
    cmd->add_option("--generations", o->generations, "Generations (overrides the experiment's)");
    cmd->add_flag("--resume", o->resume, "Continue the run in --out from its checkpoint");
    cmd->add_option("--interventions", o->interventions,
                    "Replay the edited rule sets of a run (its interventions.json) at their "
                    "generations");
    cmd->add_flag("-q,--quiet", o->quiet, "No progress lines");
    cmd->add_option("--save-every", o->saveEvery,
                    "Seconds between writes of the checkpoint and the run's files (0 = every "
                    "generation); the last generation, Ctrl-C and the end always write them")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--mpi", o->mpi,
                  "Spread each generation's trials over the ranks mpirun or srun started (each "
                  "with --threads); rank 0 writes the run directory, the result is the same");
    return [=]() {
        if (!o->mpi) return learn(*o);
#ifdef SAMUEL_HAVE_MPI
        return learnAcrossRanks(*o);
#else
        throw std::runtime_error("--mpi: this samuel was built without MPI");
#endif
    };
}

}  // namespace samuel::app::cli
