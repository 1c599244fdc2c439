#pragma once
/// The run directory of a learning run: experiment.json (resolved), curve.csv,
/// champion.rules, checkpoint.json (rewritten atomically, at most once a second by default and
/// always after the last generation), baselines.json
/// (hand-coded reference behaviours on the same test trials), summary.json (the champion
/// re-tested on fresh trials, at the end), run.log, and the instruments (docs/instruments.md):
/// operators.csv (the operator ledger), lineage.csv (the champion's ancestry) and
/// strengths.csv (do strengths sort rules by the payoffs they see?), and interventions.json
/// when a person put edited rule sets into the run.

#include <chrono>
#include <filesystem>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "core/learn/ga/learner.h"

namespace samuel::core {

/// A success rate as a percentage with one decimal, e.g. "67.8 %".
std::string percent(double rate);

/// Writes a learner's progress to a folder; it only writes files (what to write is measured
/// elsewhere). Used by `samuel learn` and the GUI alike.
class RunDirectory {
public:
    /// Opens dir (creating it). A folder that already holds a checkpoint is refused unless
    /// resuming, so a finished run is never overwritten by accident.
    RunDirectory(std::filesystem::path dir, bool resuming);
    /// A run directory that measures as the others do and writes nothing: the other ranks of
    /// a `samuel learn --mpi` job, which compute every step with rank 0, which writes.
    static RunDirectory readOnly(std::filesystem::path dir);
    /// False for readOnly() ones.
    bool writes() const { return writes_; }

    /// Writes what a new run of any learner starts with: experiment.json, checkpoint.json,
    /// curve.csv, and the log's first line.
    void begin(const Experiment& e, const nlohmann::json& checkpoint,
               const std::vector<GenerationRecord>& curve);
    /// Writes baselines.json (the baselines measured on the run's test trials) and logs them.
    void writeBaselines(const Experiment& e, const std::vector<BaselineScore>& scores);
    /// Rewrites checkpoint.json (first) and curve.csv.
    void progress(const nlohmann::json& checkpoint, const std::vector<GenerationRecord>& curve);
    /// Appends a generation's line to run.log.
    void logGeneration(const GenerationRecord& rec, double elapsedSeconds);
    /// Writes summary.json for a champion and its fresh re-test, and logs it; `retest`'s
    /// keys (fresh_retest.h), when given, join the champion's.
    void summarize(int generation, int testTrials, double testRate, const TrialSummary& fresh,
                   const nlohmann::json* retest = nullptr);
    /// The champion line from its parts.
    static std::string championLine(int generation, int testTrials, double testRate,
                                    const TrialSummary& fresh);
    /// Records one generation: its log line always; the files (checkpoint first, then curve,
    /// champion and instruments) when the save interval has passed since they were last
    /// written, or the run is finished. A crash loses at most that interval's generations,
    /// which a resume computes again to the same results.
    void record(const Learner& learner, const GenerationRecord& rec, double elapsedSeconds);
    /// Writes the files of every recorded generation not yet written (on pause, stop, exit).
    void flush(const Learner& learner);
    /// Seconds between two writes of the files by record(); 0 writes every generation. A
    /// paper run's checkpoint is about 1 MB, and writing it every generation was a fifth of
    /// the run's time on two threads.
    void setSaveInterval(double seconds) { saveInterval_ = seconds; }
    /// Ends a finished run: tests the champion on `freshTrials` layouts no checkpoint has
    /// seen (its 200-trial score is the best of many on the same layouts, so biased upward),
    /// writes summary.json and logs the result. Returns the fresh test.
    TrialSummary finish(const Learner& learner, int freshTrials = 1000);
    /// What summary.json's `champion` adds to championLine(): the seed that beats it when one
    /// does, and its fresh score under the transfer profile ("; the seed dodge-and-seek does
    /// better on those fresh trials (74.2 %); under reality 66.5 %"); "" without either.
    static std::string retestLine(const nlohmann::json& champion);
    /// One line for people: the champion's generation, test score and fresh score.
    static std::string championLine(const Learner& learner, const TrialSummary& fresh);
    /// Rewrites operators.csv, strengths.csv and lineage.csv from the learner's ledger.
    void writeInstruments(const Learner& learner);
    /// Rewrites interventions.json (once the run has any): every edited rule set put into the
    /// run, with its generation, so a replay or a resume applies it again.
    void writeInterventions(const Learner& learner);
    /// Appends a line to run.log.
    void log(const std::string& line);

    /// Resumes the learner from dir/checkpoint.json.
    static Learner resume(const std::filesystem::path& dir, int threads);
    /// The run time (seconds, pauses excluded) logged in dir/run.log when `generation` was
    /// recorded (its last such line), or 0 when none was: a resumed run counts on from it.
    static double loggedElapsed(const std::filesystem::path& dir, int generation);

    const std::filesystem::path& path() const { return dir_; }

    /// When the curve's last row is a Figure-2 point below generation 0's, by how much:
    /// "generation 25's point, 81.0 %, is 7.5 points below generation 0's 88.5 % (95 %
    /// interval of the difference -14.1 to -0.9 points, unpaired: conservative)"; empty
    /// otherwise. Both points were measured on `testTrials` trials.
    static std::string belowStartLine(const std::vector<GenerationRecord>& curve, int testTrials);

    /// The curve as CSV text (header row first; checkpoint columns empty elsewhere).
    static std::string curveCsv(const std::vector<GenerationRecord>& curve);
    /// Reads curveCsv()'s text back, columns by name (files without `episodes` read 0).
    /// Throws std::runtime_error naming the line and column that is wrong.
    static std::vector<GenerationRecord> curveFromCsv(const std::string& text);

private:
    explicit RunDirectory(std::filesystem::path dir);
    // Writes dir/name atomically unless read-only.
    void put(const char* name, const std::string& text) const;

    std::filesystem::path dir_;
    bool writes_ = true;
    double saveInterval_ = 1.0;
    std::chrono::steady_clock::time_point lastSave_ = std::chrono::steady_clock::now();
    bool unsaved_ = false;
};

/// Starts a new run in dir, as `samuel learn` and the Studio both do: writes the run's first
/// files, measures the baselines on its test trials (hundreds of episodes: call it off the
/// GUI thread), writes them and returns them.
std::vector<BaselineScore> startRun(RunDirectory& dir, const Experiment& e,
                                    const nlohmann::json& checkpoint,
                                    const std::vector<GenerationRecord>& curve, int threads);
/// startRun() for a SAMUEL learner.
std::vector<BaselineScore> startRun(RunDirectory& dir, const Learner& learner);

}  // namespace samuel::core
