#include "learn/run_directory.h"

#include <algorithm>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "resources.h"
#include "rules/rule_text.h"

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

std::string RunDirectory::curveCsv(const std::vector<GenerationRecord>& curve) {
    std::string out =
        "generation,best_fitness,mean_fitness,worst_fitness,mean_rules,min_rules,max_rules,"
        "baseline,best_successes,test50_best_successes,test200_success_rate,tested_rule_set\n";
    for (const auto& r : curve) {
        out += std::to_string(r.generation) + "," + formatNumber(r.bestFitness) + "," +
               formatNumber(r.meanFitness) + "," + formatNumber(r.worstFitness) + "," +
               formatNumber(r.meanRules) + "," + std::to_string(r.minRules) + "," +
               std::to_string(r.maxRules) + "," + formatNumber(r.baseline) + "," +
               std::to_string(r.bestSuccesses) + ",";
        if (r.checkpoint)
            out += std::to_string(r.test50BestSuccesses) + "," +
                   formatNumber(r.test200SuccessRate) + "," + r.testedRuleSet;
        else
            out += ",,";
        out += "\n";
    }
    return out;
}

void RunDirectory::log(const std::string& line) {
    std::ofstream f(dir_ / "run.log", std::ios::app);
    const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
    f << stamp << "  " << line << "\n";
}

std::vector<BaselineScore> RunDirectory::start(const Learner& learner) {
    const Experiment& e = learner.experiment();
    writeFileAtomic(dir_ / "experiment.json", experimentToJson(e).dump(2) + "\n");
    writeFileAtomic(dir_ / "checkpoint.json", learner.checkpointJson().dump() + "\n");
    writeFileAtomic(dir_ / "curve.csv", curveCsv(learner.curve()));
    log("run started: experiment '" + e.name + "', master seed " + std::to_string(e.masterSeed));
    const std::vector<BaselineScore> scores = measureBaselines(e, learner.threads());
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
    writeFileAtomic(dir_ / "baselines.json", j.dump(2) + "\n");
    log(line);
    return scores;
}

void RunDirectory::record(const Learner& learner, const GenerationRecord& rec, double elapsed) {
    // The checkpoint goes first: whatever a crash interrupts after it is rewritten on resume.
    writeFileAtomic(dir_ / "checkpoint.json", learner.checkpointJson().dump() + "\n");
    writeFileAtomic(dir_ / "curve.csv", curveCsv(learner.curve()));
    writeInstruments(learner);
    writeInterventions(learner);
    const Champion& c = learner.champion();
    if (c.generation >= 0) {
        RuleSet rs = c.rules;
        std::string header = "# champion of run '" + learner.experiment().name + "': generation " +
                             std::to_string(c.generation) + ", " +
                             formatNumber(100 * c.successRate) + " % success on the final trials\n";
        writeFileAtomic(dir_ / "champion.rules", header + printRuleSet(rs));
    }
    std::string line = "generation " + std::to_string(rec.generation) + ": best " +
                       formatNumber(rec.bestFitness) + " mean " + formatNumber(rec.meanFitness) +
                       " rules " + formatNumber(rec.meanRules);
    if (rec.checkpoint)
        line += " test50 " + std::to_string(rec.test50BestSuccesses) + " test200 " +
                formatNumber(rec.test200SuccessRate);
    line += " elapsed " + formatNumber(elapsed) + " s";
    log(line);
}

void RunDirectory::writeInstruments(const Learner& learner) {
    const Ledger& l = learner.ledger();
    writeFileAtomic(dir_ / "operators.csv", Ledger::rowsCsv(l.rows()));
    writeFileAtomic(dir_ / "strengths.csv", Ledger::strengthsCsv(l.strengths()));
    const Champion& c = learner.champion();
    if (c.generation >= 0)
        writeFileAtomic(dir_ / "lineage.csv", Ledger::lineageCsv(l.lineage(c.rules.name)));
}

std::string percent(double rate) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f %%", 100 * rate);
    return buf;
}

TrialSummary RunDirectory::finish(const Learner& learner, int freshTrials) {
    const Champion& c = learner.champion();
    TrialSummary fresh;
    if (c.generation >= 0) fresh = learner.test(c.rules, Stream::FreshTest, freshTrials);
    const nlohmann::json j = {{"champion",
                               {{"generation", c.generation},
                                {"test_trials", learner.experiment().protocol.finalTrials},
                                {"test_success_rate", c.successRate},
                                {"fresh_trials", fresh.trials},
                                {"fresh_success_rate", fresh.successRate()},
                                {"fresh_collisions", fresh.collisions},
                                {"fresh_timeouts", fresh.timeouts}}}};
    writeFileAtomic(dir_ / "summary.json", j.dump(2) + "\n");
    log("run finished: " + championLine(learner, fresh));
    return fresh;
}

std::string RunDirectory::championLine(const Learner& learner, const TrialSummary& fresh) {
    const Champion& c = learner.champion();
    if (c.generation < 0) return "no champion";
    return "champion from generation " + std::to_string(c.generation) + ", " +
           percent(c.successRate) + " on the " +
           std::to_string(learner.experiment().protocol.finalTrials) + " test trials, " +
           percent(fresh.successRate()) + " on " + std::to_string(fresh.trials) + " fresh trials";
}

void RunDirectory::writeInterventions(const Learner& learner) {
    if (learner.interventions().empty() && !std::filesystem::exists(dir_ / "interventions.json"))
        return;
    writeFileAtomic(dir_ / "interventions.json",
                    interventionsToJson(learner.interventions()).dump(1) + "\n");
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
