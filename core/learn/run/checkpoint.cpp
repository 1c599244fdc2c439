// The learner's checkpoint: everything a resume needs, as JSON (rule sets in the text format).
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/learn/ga/learner.h"
#include "core/learn/run/experiment.h"
#include "core/rules/rule_text.h"

namespace samuel::core {

// One field list serves both directions of the checkpoint's curve rows.
// With defaults, so checkpoints written before a field existed still read.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE_WITH_DEFAULT(GenerationRecord, generation, bestFitness,
                                                meanFitness, worstFitness, meanRules, minRules,
                                                maxRules, baseline, bestSuccesses, checkpoint,
                                                test50BestSuccesses, test200SuccessRate,
                                                testedRuleSet, episodes, reality200SuccessRate,
                                                polished, polishImproved)

nlohmann::json curveToJson(const std::vector<GenerationRecord>& curve) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& r : curve) j.push_back(r);
    return j;
}

std::vector<GenerationRecord> curveFromJson(const nlohmann::json& j) {
    std::vector<GenerationRecord> curve;
    for (const auto& r : j) curve.push_back(r.get<GenerationRecord>());
    return curve;
}

namespace {

RuleSet parseOrThrow(const std::string& text, const std::string& what) {
    ParseResult r = parseRuleSet(text);
    if (!r.ok())
        throw std::runtime_error("checkpoint: " + what + ": " +
                                 r.diagnostics.front().format("rules"));
    return std::move(r.ruleSet);
}

// The population as last evaluated, so a run opened from its checkpoint shows what the
// generation scored (the population above is already the next, unevaluated one).
nlohmann::json summariesToJson(const std::vector<MemberSummary>& summaries) {
    nlohmann::json out = nlohmann::json::array();
    for (const MemberSummary& m : summaries)
        out.push_back({{"name", m.name},
                       {"origin", m.origin},
                       {"born", m.born},
                       {"mean_rule_age", m.meanRuleAge},
                       {"fitness", m.fitness},
                       {"successes", m.successes},
                       {"trials", m.trials},
                       {"rules", printRuleSet(m.ruleSet)}});
    return out;
}

std::vector<MemberSummary> summariesFromJson(const nlohmann::json& j) {
    std::vector<MemberSummary> out;
    for (const auto& m : j) {
        MemberSummary s;
        s.name = m.at("name");
        s.origin = m.at("origin");
        s.born = m.at("born");
        s.meanRuleAge = m.at("mean_rule_age");
        s.fitness = m.at("fitness");
        s.successes = m.at("successes");
        s.trials = m.at("trials");
        s.ruleSet = parseOrThrow(m.at("rules"), "summaries");
        s.rules = int(s.ruleSet.rules.size());
        out.push_back(std::move(s));
    }
    return out;
}

}  // namespace

nlohmann::json Learner::checkpointJson() const {
    nlohmann::json pop = nlohmann::json::array();
    for (const Member& m : state_.population)
        pop.push_back({{"born", m.born},
                       {"rules", printRuleSet(m.rules)},
                       {"past_payoff", m.pastPayoff},
                       {"past_trials", m.pastTrials},
                       {"breeding",
                        {{"parent", m.breeding.parent},
                         {"mate", m.breeding.mate},
                         {"ops", m.breeding.ops},
                         {"deleted", m.breeding.deleted},
                         {"parent_rules", printRuleSet(m.breeding.parentRules)}}}});
    nlohmann::json j = {{"format", "samuel-checkpoint-1"},
                        {"experiment", experimentToJson(experiment_)},
                        {"generation", state_.generation},
                        {"baseline", state_.baseline},
                        {"next_rule_id", state_.nextRuleId},
                        {"ledger", state_.ledger.toJson()},
                        {"interventions", interventionsToJson(interventions_)},
                        {"population", pop},
                        {"curve", curveToJson(curve_)},
                        {"summaries", summariesToJson(state_.summaries)},
                        {"episodes", state_.episodes},
                        {"champion",
                         {{"generation", state_.champion.generation},
                          {"success_rate", state_.champion.successRate},
                          {"rules", printRuleSet(state_.champion.rules)}}}};
    // Only a run that keeps its best has the key, so the paper's checkpoints read as before.
    if (experiment_.keep.pool > 0) j["kept"] = keptToJson(state_.kept, state_.raced);
    return j;
}

Experiment checkpointExperiment(const nlohmann::json& checkpoint, const std::string& format,
                                const std::string& notThis) {
    if (checkpoint.value("format", "") != format) throw std::runtime_error(notThis);
    ConfigErrors errors;
    Experiment e = experimentFromJson(checkpoint.at("experiment"), ".", errors);
    // A run carries its population: seed files moved or deleted since do not stop it from
    // being read or resumed.
    std::erase_if(errors.messages,
                  [](const std::string& m) { return m.starts_with("key 'seeds': rule file '"); });
    if (!errors.empty()) throw std::runtime_error(errors.join("experiment"));
    return e;
}

Learner Learner::fromCheckpoint(const nlohmann::json& j, int threads) {
    try {
        Learner l;
        l.experiment_ =
            checkpointExperiment(j, "samuel-checkpoint-1", "not a Samuel Studio checkpoint");
        l.threads_ = threads;
        l.state_.generation = j.at("generation");
        l.state_.baseline = j.at("baseline");
        l.state_.nextRuleId = j.value("next_rule_id", 1);
        if (j.contains("ledger")) l.state_.ledger = Ledger::fromJson(j.at("ledger"));
        if (j.contains("interventions"))
            l.interventions_ = interventionsFromJson(j.at("interventions"), "checkpoint");
        for (const auto& m : j.at("population")) {
            Member mem;
            mem.born = m.at("born");
            mem.rules = parseOrThrow(m.at("rules"), "population");
            mem.pastPayoff = m.value("past_payoff", 0.0);
            mem.pastTrials = m.value("past_trials", 0);
            if (m.contains("breeding")) {
                const auto& b = m.at("breeding");
                mem.breeding.parent = b.at("parent");
                mem.breeding.mate = b.at("mate");
                mem.breeding.ops = b.at("ops").get<std::vector<std::string>>();
                mem.breeding.deleted = b.at("deleted");
                const std::string parent = b.at("parent_rules");
                if (!parent.empty()) mem.breeding.parentRules = parseOrThrow(parent, "parent");
            }
            l.state_.population.push_back(std::move(mem));
        }
        l.curve_ = curveFromJson(j.at("curve"));
        // Checkpoints written before summaries were kept read without them.
        if (j.contains("summaries")) l.state_.summaries = summariesFromJson(j.at("summaries"));
        l.state_.episodes = j.value("episodes", l.curve_.empty() ? 0LL : l.curve_.back().episodes);
        const auto& c = j.at("champion");
        l.state_.champion.generation = c.at("generation");
        l.state_.champion.successRate = c.at("success_rate");
        l.state_.champion.rules = parseOrThrow(c.at("rules"), "champion");
        if (j.contains("kept")) l.state_.kept = keptFromJson(j.at("kept"), l.state_.raced);
        return l;
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(std::string("checkpoint: ") + e.what());
    }
}

}  // namespace samuel::core
