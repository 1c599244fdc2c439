// The run directory: curve, champion, instruments, checkpoint and log files.
#include "core/learn/run/run_directory.h"

#include "core/learn/measure/fresh_retest.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "core/learn/measure/fresh_retest.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

RunDirectory::RunDirectory(std::filesystem::path dir, bool resuming) : dir_(std::move(dir)) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec)
        throw std::runtime_error(dir_.string() + ": cannot create run directory: " + ec.message());
    const bool hasCheckpoint = std::filesystem::exists(dir_ / "checkpoint.json");
    if (resuming && !hasCheckpoint)
        throw std::runtime_error(dir_.string() + ": no checkpoint.json to resume from");
    if (!resuming && hasCheckpoint)
        throw std::runtime_error(
            dir_.string() +
            ": already holds a run (checkpoint.json); use --resume or another --out");
}

RunDirectory::RunDirectory(std::filesystem::path dir) : dir_(std::move(dir)), writes_(false) {}

RunDirectory RunDirectory::readOnly(std::filesystem::path dir) {
    return RunDirectory(std::move(dir));
}

void RunDirectory::put(const char* name, const std::string& text) const {
    if (writes_) writeFileAtomic(dir_ / name, text);
}

void RunDirectory::log(const std::string& line) {
    if (!writes_) return;
    std::ofstream f(dir_ / "run.log", std::ios::app);
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    f << stamp << "  " << line << "\n";
}

void RunDirectory::begin(const Experiment& e, const nlohmann::json& checkpoint,
                         const std::vector<GenerationRecord>& curve) {
    put("experiment.json", experimentToJson(e).dump(2) + "\n");
    put("checkpoint.json", checkpoint.dump() + "\n");
    put("curve.csv", curveCsv(curve));
    log("run started: experiment '" + e.name + "', master seed " + std::to_string(e.masterSeed));
    lastSave_ = std::chrono::steady_clock::now();
}

void RunDirectory::writeBaselines(const Experiment& e, const std::vector<BaselineScore>& scores) {
    nlohmann::json j = {{"trials", e.protocol.finalTrials}, {"baselines", nlohmann::json::array()}};
    std::string line =
        "baselines on the " + std::to_string(e.protocol.finalTrials) + " test trials:";
    for (const auto& b : scores) {
        j["baselines"].push_back({{"name", b.name},
                                  {"success_rate", b.summary.successRate()},
                                  {"collisions", b.summary.collisions},
                                  {"timeouts", b.summary.timeouts}});
        line += " " + b.name + " " + percent(b.summary.successRate());
    }
    put("baselines.json", j.dump(2) + "\n");
    log(line);
}

std::vector<BaselineScore> startRun(RunDirectory& dir, const Experiment& e,
                                    const nlohmann::json& checkpoint,
                                    const std::vector<GenerationRecord>& curve, int threads) {
    // The baselines before the checkpoint: a run killed between the two starts again, where
    // one resumed from the checkpoint would never write them.
    std::vector<BaselineScore> scores = measureBaselines(e, threads);
    dir.writeBaselines(e, scores);
    dir.begin(e, checkpoint, curve);
    return scores;
}

std::vector<BaselineScore> startRun(RunDirectory& dir, const Learner& learner) {
    return startRun(dir, learner.experiment(), learner.checkpointJson(), learner.curve(),
                    learner.threads());
}

void RunDirectory::progress(const nlohmann::json& checkpoint,
                            const std::vector<GenerationRecord>& curve) {
    // The checkpoint goes first: whatever a crash interrupts after it is rewritten on resume.
    put("checkpoint.json", checkpoint.dump() + "\n");
    put("curve.csv", curveCsv(curve));
}

void RunDirectory::logGeneration(const GenerationRecord& rec, double elapsed) {
    std::string line = "generation " + std::to_string(rec.generation) + ": best " +
                       formatNumber(rec.bestFitness) + " mean " + formatNumber(rec.meanFitness) +
                       " rules " + formatNumber(rec.meanRules);
    if (rec.checkpoint)
        line += " test50 " + std::to_string(rec.test50BestSuccesses) + " test200 " +
                formatNumber(rec.test200SuccessRate);
    line +=
        " episodes " + std::to_string(rec.episodes) + " elapsed " + formatNumber(elapsed) + " s";
    log(line);
}

double RunDirectory::loggedElapsed(const std::filesystem::path& dir, int generation) {
    std::ifstream f(dir / "run.log");
    const std::string tag = "  generation " + std::to_string(generation) + ": ";
    double elapsed = 0;
    for (std::string line; std::getline(f, line);) {
        const auto at = line.find(tag);
        const auto e = line.rfind(" elapsed ");
        // The line logGeneration() wrote; a later line for the same generation (computed
        // again after a crash) wins.
        if (at == std::string::npos || e == std::string::npos || !line.ends_with(" s")) continue;
        try {
            elapsed = std::stod(line.substr(e + 9));
        } catch (const std::exception&) {
        }
    }
    return elapsed;
}

void RunDirectory::record(const Learner& learner, const GenerationRecord& rec, double elapsed) {
    unsaved_ = true;
    const std::chrono::duration<double> since = std::chrono::steady_clock::now() - lastSave_;
    if (learner.finished() || since.count() >= saveInterval_) flush(learner);
    logGeneration(rec, elapsed);
    if (!learner.state().keptLine.empty()) log(learner.state().keptLine);
    const std::string below =
        belowStartLine(learner.curve(), learner.experiment().protocol.finalTrials);
    if (!below.empty()) log(below);
}

void RunDirectory::flush(const Learner& learner) {
    if (!unsaved_) return;
    progress(learner.checkpointJson(), learner.curve());
    writeInstruments(learner);
    writeInterventions(learner);
    const Champion& c = learner.champion();
    if (c.generation >= 0) {
        RuleSet rs = c.rules;
        std::string header = "# champion of run '" + learner.experiment().name + "': generation " +
                             std::to_string(c.generation) + ", " +
                             formatNumber(100 * c.successRate) + " % success on the final trials\n";
        put("champion.rules", header + printRuleSet(rs));
    }
    unsaved_ = false;
    lastSave_ = std::chrono::steady_clock::now();
}

void RunDirectory::writeInstruments(const Learner& learner) {
    const Ledger& l = learner.ledger();
    put("operators.csv", Ledger::rowsCsv(l.rows()));
    put("strengths.csv", Ledger::strengthsCsv(l.strengths()));
    const Champion& c = learner.champion();
    if (c.generation >= 0) put("lineage.csv", Ledger::lineageCsv(l.lineage(c.rules.name)));
}

std::string percent(double rate) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * rate);
    return buf;
}

void RunDirectory::summarize(int generation, int testTrials, double testRate,
                             const TrialSummary& fresh, const nlohmann::json* retest) {
    nlohmann::json j = {{"champion",
                         {{"generation", generation},
                          {"test_trials", testTrials},
                          {"test_success_rate", testRate},
                          {"fresh_trials", fresh.trials},
                          {"fresh_success_rate", fresh.successRate()},
                          {"fresh_collisions", fresh.collisions},
                          {"fresh_timeouts", fresh.timeouts}}}};
    if (retest) j["champion"].update(*retest);
    put("summary.json", j.dump(2) + "\n");
    std::string line = "run finished: " + championLine(generation, testTrials, testRate, fresh);
    if (retest) line += retestLine(*retest);
    log(line);
}

std::string RunDirectory::retestLine(const nlohmann::json& champion) {
    std::string line;
    // A seed that beats the champion first: what matters most is said where it is seen.
    if (champion.contains("best_seed") && champion.at("best_seed").value("beats_champion", false)) {
        const nlohmann::json& b = champion.at("best_seed");
        line += "; the seed " + b.value("name", std::string("?"));
        line += " does better on those fresh trials (";
        line += percent(b.value("fresh_success_rate", 0.0)) + ")";
    }
    if (champion.contains("transfer")) {
        const nlohmann::json& t = champion.at("transfer");
        line += "; under " + t.value("profile", std::string("the transfer profile"));
        line += " " + percent(t.value("success_rate", 0.0));
    }
    return line;
}

TrialSummary RunDirectory::finish(const Learner& learner, int freshTrials) {
    flush(learner);
    const Champion& c = learner.champion();
    if (c.generation < 0) {
        summarize(c.generation, learner.experiment().protocol.finalTrials, c.successRate, {});
        return {};
    }
    const FreshRetest r =
        freshRetest(learner.experiment(), c.rules, freshTrials, learner.threads());
    const nlohmann::json j = freshRetestJson(learner.experiment(), r);
    summarize(c.generation, learner.experiment().protocol.finalTrials, c.successRate, r.champion,
              &j);
    return r.champion;
}

std::string RunDirectory::championLine(int generation, int testTrials, double testRate,
                                       const TrialSummary& fresh) {
    if (generation < 0) return "no champion";
    return "champion from generation " + std::to_string(generation) + ", " + percent(testRate) +
           " on the " + std::to_string(testTrials) + " test trials, " +
           percent(fresh.successRate()) + " on " + std::to_string(fresh.trials) + " fresh trials";
}

std::string RunDirectory::championLine(const Learner& learner, const TrialSummary& fresh) {
    const Champion& c = learner.champion();
    return championLine(c.generation, learner.experiment().protocol.finalTrials, c.successRate,
                        fresh);
}

void RunDirectory::writeInterventions(const Learner& learner) {
    if (learner.interventions().empty() && !std::filesystem::exists(dir_ / "interventions.json"))
        return;
    put("interventions.json", interventionsToJson(learner.interventions()).dump(1) + "\n");
}

Learner RunDirectory::resume(const std::filesystem::path& dir, int threads) {
    Learner l = Learner::fromCheckpoint(readJsonFile(dir / "checkpoint.json"), threads);
    // An intervention made after the last checkpoint is in interventions.json only.
    if (std::filesystem::exists(dir / "interventions.json")) {
        const auto known = l.interventions();
        for (Intervention& iv : loadInterventions(dir / "interventions.json"))
            if (iv.generation >= l.generation() &&
                std::find(known.begin(), known.end(), iv) == known.end())
                l.planIntervention(std::move(iv));
    }
    return l;
}

}  // namespace samuel::core
