// A sweep's run: started, resumed or left alone, and its row read from its files.
#include "core/sweep/sweep_run.h"

#include <unistd.h>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/learn/run/experiment.h"
#include "core/learn/run/run_directory.h"
#include "core/resources.h"

namespace samuel::core {

namespace {

constexpr const char* kHostLine = "sweep run on host ";

std::string hostName() {
    char buf[256] = {};
    return gethostname(buf, sizeof buf - 1) == 0 ? std::string(buf) : std::string("unknown");
}

// The host named by run.log's last sweep line ("" when none).
std::string loggedHost(const std::filesystem::path& dir) {
    std::ifstream f(dir / "run.log");
    std::string line, host;
    while (std::getline(f, line))
        if (const auto at = line.find(kHostLine); at != std::string::npos)
            host = line.substr(at + std::char_traits<char>::length(kHostLine));
    return host;
}

}  // namespace

void checkSweepRuns(const SweepPlan& plan, const std::filesystem::path& out) {
    std::string bad;
    for (const SweepRun& run : plan.runs) {
        const std::filesystem::path file = out / run.dirName / "experiment.json";
        if (!std::filesystem::exists(file)) continue;
        nlohmann::json held;
        try {
            held = readJsonFile(file);
        } catch (const std::exception&) {
            // Unreadable: the run never got past its first write; it starts again.
            continue;
        }
        if (held == experimentToJson(run.experiment)) continue;
        bad += "\n  ";
        bad += file.string();
    }
    if (!bad.empty())
        throw std::runtime_error(out.string() +
                                 ": these runs hold other experiments than the plan's (was the "
                                 "plan changed?); give the sweep another --out:" +
                                 bad);
}

bool sweepRunFinished(const std::filesystem::path& dir) {
    return std::filesystem::exists(dir / "summary.json");
}

bool runSweepItem(const SweepRun& run, const std::filesystem::path& dir, int threads,
                  const std::atomic<bool>* cancel) {
    if (sweepRunFinished(dir)) return true;
    if (run.experiment.learner != LearnerKind::Samuel)
        throw std::runtime_error(run.dirName +
                                 ": sweeps run SAMUEL experiments; run the reference learner "
                                 "with samuel learn");
    const bool resume = std::filesystem::exists(dir / "checkpoint.json");
    RunDirectory rd(dir, resume);
    Learner l = resume ? RunDirectory::resume(dir, threads) : Learner(run.experiment, {}, threads);
    const double before = resume ? RunDirectory::loggedElapsed(dir, l.generation() - 1) : 0.0;
    if (resume) {
        rd.log("resumed at generation " + std::to_string(l.generation()));
        if (!l.curve().empty()) rd.record(l, l.curve().back(), before);
    } else {
        startRun(rd, l);
    }
    rd.log(kHostLine + hostName());
    const auto t0 = std::chrono::steady_clock::now();
    while (!l.finished()) {
        const auto rec = l.step(cancel);
        if (!rec) {
            rd.flush(l);
            rd.log("interrupted before generation " + std::to_string(l.generation()));
            return false;
        }
        rd.record(
            l, *rec,
            before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    rd.finish(l);
    return true;
}

SweepRow readSweepRow(const SweepRun& run, const std::filesystem::path& dir) {
    SweepRow row;
    row.run = run.dirName;
    row.configuration = run.configuration;
    row.overrides = run.overrides;
    row.masterSeed = run.masterSeed;
    const auto curve = RunDirectory::curveFromCsv(readTextFile(dir / "curve.csv"));
    for (const GenerationRecord& r : curve) {
        if (r.checkpoint) row.points.emplace_back(r.generation, r.test200SuccessRate);
        row.episodes = r.episodes;
    }
    const nlohmann::json s = readJsonFile(dir / "summary.json").at("champion");
    row.championGeneration = s.value("generation", -1);
    row.championTest = s.value("test_success_rate", -1.0);
    row.championFresh = s.value("fresh_success_rate", -1.0);
    if (s.contains("transfer")) row.championTransfer = s.at("transfer").value("success_rate", -1.0);
    row.seconds = curve.empty() ? 0 : RunDirectory::loggedElapsed(dir, curve.back().generation);
    row.host = loggedHost(dir);
    return row;
}

}  // namespace samuel::core
