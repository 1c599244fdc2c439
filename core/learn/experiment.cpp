#include "learn/experiment.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "resources.h"

namespace samuel::core {

namespace {

void readTask(ConfigReader& parent, Task& t) {
    ConfigReader r(parent.object("task"), "task", parent.errors());
    r.number("room_width_in", t.roomWidth, 60, 10000);
    r.number("room_height_in", t.roomHeight, 60, 10000);
    r.number("start_x_in", t.startX, 0, 10000);
    r.number("start_y_in", t.startY, 0, 10000);
    r.number("start_heading_deg", t.startHeading, -180, 180);
    r.number("goal_x_in", t.goalX, 0, 10000);
    r.number("goal_y_in", t.goalY, 0, 10000);
    r.number("goal_radius_in", t.goalRadius, 1, 1000);
    r.integer("max_steps", t.maxSteps, 1, 10000);
    r.number("robot_radius_in", t.robotRadius, 1, 100);
    ConfigReader o(r.object("obstacles"), "task.obstacles", parent.errors());
    o.integer("min_per_region", t.obstacles.minPerRegion, 0, 10);
    o.integer("max_per_region", t.obstacles.maxPerRegion, 0, 10);
    o.number("small_side_in", t.obstacles.smallSide, 1, 1000);
    o.number("large_side_in", t.obstacles.largeSide, 1, 1000);
    o.number("large_chance", t.obstacles.largeChance, 0, 1);
    o.number("clearance_in", t.obstacles.clearance, 0, 1000);
    o.number("quarter_overlap", t.obstacles.quarterOverlap, 0, 0.5);
    o.number("centre_fraction", t.obstacles.centreFraction, 0.05, 1);
    ConfigReader p(r.object("payoff"), "task.payoff", parent.errors());
    p.number("success_base", t.payoff.successBase, 0, 10);
    p.number("success_step_weight", t.payoff.successStepWeight, 0, 10);
    p.number("timeout_weight", t.payoff.timeoutWeight, 0, 10);
    p.number("collision_payoff", t.payoff.collisionPayoff, -10, 10);
    auto inside = [&](double x, double y, const char* what) {
        if (x < 0 || y < 0 || x > t.roomWidth || y > t.roomHeight)
            parent.errors().messages.push_back(std::string("key 'task.") + what +
                                               "': must lie inside the room");
    };
    inside(t.startX, t.startY, "start_x_in");
    inside(t.goalX, t.goalY, "goal_x_in");
    if (t.obstacles.minPerRegion > t.obstacles.maxPerRegion)
        parent.errors().messages.push_back(
            "key 'task.obstacles.min_per_region': must not exceed max_per_region");
}

void readGa(ConfigReader& parent, GaSettings& g) {
    ConfigReader r(parent.object("ga"), "ga", parent.errors());
    r.integer("population_size", g.populationSize, 2, 100000);
    r.integer("trials_per_evaluation", g.trialsPerEvaluation, 1, 100000);
    r.boolean("common_layouts", g.commonLayouts);
    r.integer("generations", g.generations, 0, 100000);
    std::string selection = selectionName(g.selection);
    r.choice("selection", selection, {"proportional", "ranking"});
    g.selection = selection == "ranking" ? Selection::Ranking : Selection::Proportional;
    r.number("baseline_rate", g.baselineRate, 0, 1);
    r.number("ranking_pressure", g.rankingPressure, 1, 2);
    r.integer("elitism", g.elitism, 0, 1000);
    r.boolean("elite_memory", g.eliteMemory);
    r.number("crossover_rate", g.crossoverRate, 0, 1);
    r.boolean("crossover_pair_homologs", g.crossoverPairHomologs);
    r.boolean("crossover_pair_variants", g.crossoverPairVariants);
    r.integer("new_rules_per_generation", g.newRulesPerGeneration, 0, 100);
    r.number("operator_chance", g.operatorChance, 0, 1);
    r.number("shift_chance", g.shiftChance, 0, 1);
    r.integer("screen_trials", g.screenTrials, 0, 100000);
    ConfigReader o(r.object("operator_rates"), "ga.operator_rates", parent.errors());
    o.number("mutate", g.mutateRate, 0, 100);
    o.number("creep", g.creepRate, 0, 100);
    o.number("specialize", g.specializeRate, 0, 100);
    o.number("generalize", g.generalizeRate, 0, 100);
    o.number("cover", g.coverRate, 0, 100);
    o.number("avoid", g.avoidRate, 0, 100);
    o.number("merge", g.mergeRate, 0, 100);
    r.number("generalize_level", g.generalizeLevel, 0, 4);
    r.integer("incubation", g.incubation, 0, 1000);
    r.number("min_activity", g.minActivity, 0, 1);
    r.number("min_strength", g.minStrength, -10, 10);
    r.number("activity_update", g.activityUpdate, 0, 1);
    r.number("activity_decay", g.activityDecay, 0, 1);
    r.number("new_rule_activity", g.newRuleActivity, 0, 1);
    r.number("new_rule_penalty", g.newRulePenalty, -1, 1);
    r.number("delete_trigger", g.deleteTrigger, 0, 1);
    r.number("subsume_factor", g.subsumeFactor, 0, 100);
    r.integer("max_rules", g.maxRules, 1, 100000);
    r.integer("seed_variant_mutations", g.seedVariantMutations, 0, 100);
    r.boolean("specialize_all_attributes", g.specializeAllAttributes);
    r.boolean("mutate_all_attributes", g.mutateAllAttributes);
    std::string mode = generationModeName(g.generationMode);
    r.choice("generation_mode", mode, {"single", "four_phase"});
    g.generationMode = mode == "four_phase" ? GenerationMode::FourPhase : GenerationMode::Single;
    r.boolean("paired_parents", g.pairedParents);
    r.number("alpha", g.credit.alpha, 0, 1);
    r.number("beta", g.credit.beta, 0, 100);
    r.number("roulette_bias", g.interpreter.rouletteBias, 0, 100);
    r.number("specificity_bid", g.interpreter.specificityBid, 0, 100);
    std::string tieBreak = g.interpreter.episodeTieBreak ? "episode" : "step";
    r.choice("tie_break", tieBreak, {"step", "episode"});
    g.interpreter.episodeTieBreak = tieBreak == "episode";
    if (g.elitism >= g.populationSize)
        parent.errors().messages.push_back("key 'ga.elitism': must be below population_size");
}

void readProtocol(ConfigReader& parent, ProtocolSettings& p) {
    ConfigReader r(parent.object("protocol"), "protocol", parent.errors());
    r.integer("every", p.every, 1, 100000);
    r.integer("candidates", p.candidates, 1, 100000);
    r.integer("screen_trials", p.screenTrials, 1, 1000000);
    r.integer("final_trials", p.finalTrials, 1, 1000000);
}

void readReference(ConfigReader& parent, ReferenceSettings& s) {
    ConfigReader r(parent.object("reference"), "reference", parent.errors());
    std::string inputs = s.inputs == PolicyInputs::Virtual ? "virtual" : "ring";
    r.choice("inputs", inputs, {"virtual", "ring"});
    s.inputs = inputs == "virtual" ? PolicyInputs::Virtual : PolicyInputs::Ring;
    r.integer("hidden", s.hidden, 1, 256);
    r.integer("population", s.population, 0, 10000);
    if (s.population == 1 || s.population == 2 || s.population == 3)
        parent.errors().messages.push_back(
            "key 'reference.population': CMA-ES needs at least 4 (or 0 for its default)");
    r.number("sigma0", s.sigma0, 1e-6, 100);
    r.integer("trials", s.trialsPerEvaluation, 1, 100000);
    r.integer("redraw_every", s.redrawEvery, 1, 1000000);
    r.integer("generations", s.generations, 0, 1000000);
    r.integer("episodes", s.episodes, 0, 2000000000);
}

}  // namespace

Experiment experimentFromJson(const nlohmann::json& j, const std::filesystem::path& baseDir,
                              ConfigErrors& errors) {
    Experiment e;
    ConfigReader r(j, "", errors);
    r.string("name", e.name);
    r.seed("master_seed", e.masterSeed);
    readTask(r, e.task);
    readGa(r, e.ga);
    readProtocol(r, e.protocol);
    std::string learner = e.learner == LearnerKind::Samuel ? "samuel" : "cmaes-mlp";
    r.choice("learner", learner, {"samuel", "cmaes-mlp"});
    e.learner = learner == "samuel" ? LearnerKind::Samuel : LearnerKind::CmaesMlp;
    readReference(r, e.reference);
    if (e.protocol.candidates > e.ga.populationSize)
        errors.messages.push_back("key 'protocol.candidates': must not exceed ga.population_size");
    // Profiles: a shipped name, a path relative to the experiment, or an inline object.
    auto profile = [&](const char* key, std::string& name, Profile& out) {
        if (r.has(key)) {
            const nlohmann::json& pj = j.at(key);
            if (pj.is_object()) {
                ConfigErrors pe;
                out = profileFromJson(pj, pe);
                for (auto& m : pe.messages) errors.messages.push_back(std::string(key) + "." + m);
                name = out.name;
                return;
            }
            if (!pj.is_string()) {
                errors.messages.push_back(std::string("key '") + key +
                                          "': expected a profile name, path or object");
                return;
            }
            name = pj.get<std::string>();
        }
        try {
            // A file name resolves against the experiment's folder; a bare name is shipped.
            const std::filesystem::path p(name);
            const bool isFile = p.extension() == ".json" || p.has_parent_path();
            out = loadProfile(isFile && p.is_relative() ? (baseDir / p).string() : name);
        } catch (const std::exception& ex) {
            errors.messages.push_back(std::string("key '") + key + "': " + ex.what());
        }
    };
    profile("training_profile", e.trainingProfileName, e.trainingProfile);
    profile("test_profile", e.testProfileName, e.testProfile);
    std::vector<std::string> seeds;
    r.strings("seeds", seeds);
    for (const auto& s : seeds) {
        std::filesystem::path p(s);
        if (p.is_relative()) {
            if (std::filesystem::exists(baseDir / p))
                p = baseDir / p;
            else
                p = resourcePath(s);
        }
        if (!std::filesystem::exists(p))
            errors.messages.push_back("key 'seeds': rule file '" + s + "' not found");
        e.seedFiles.push_back(p.lexically_normal().string());
    }
    r.numbers("seed_weights", e.seedWeights, 0, 1e6);
    if (!e.seedWeights.empty()) {
        double sum = 0;
        for (double w : e.seedWeights) sum += w;
        if (e.seedWeights.size() != e.seedFiles.size())
            errors.messages.push_back(
                "key 'seed_weights': " + std::to_string(e.seedWeights.size()) + " weights for " +
                std::to_string(e.seedFiles.size()) + " seeds; give one per seed");
        else if (!(sum > 0))
            errors.messages.push_back("key 'seed_weights': at least one weight must be above 0");
    }
    r.finish();
    return e;
}

nlohmann::json experimentToJson(const Experiment& e) {
    const Task& t = e.task;
    const GaSettings& g = e.ga;
    nlohmann::json j;
    j["name"] = e.name;
    j["master_seed"] = e.masterSeed;
    j["task"] = {{"room_width_in", t.roomWidth},
                 {"room_height_in", t.roomHeight},
                 {"start_x_in", t.startX},
                 {"start_y_in", t.startY},
                 {"start_heading_deg", t.startHeading},
                 {"goal_x_in", t.goalX},
                 {"goal_y_in", t.goalY},
                 {"goal_radius_in", t.goalRadius},
                 {"max_steps", t.maxSteps},
                 {"robot_radius_in", t.robotRadius},
                 {"obstacles",
                  {{"min_per_region", t.obstacles.minPerRegion},
                   {"max_per_region", t.obstacles.maxPerRegion},
                   {"small_side_in", t.obstacles.smallSide},
                   {"large_side_in", t.obstacles.largeSide},
                   {"large_chance", t.obstacles.largeChance},
                   {"clearance_in", t.obstacles.clearance},
                   {"quarter_overlap", t.obstacles.quarterOverlap},
                   {"centre_fraction", t.obstacles.centreFraction}}},
                 {"payoff",
                  {{"success_base", t.payoff.successBase},
                   {"success_step_weight", t.payoff.successStepWeight},
                   {"timeout_weight", t.payoff.timeoutWeight},
                   {"collision_payoff", t.payoff.collisionPayoff}}}};
    j["training_profile"] = profileToJson(e.trainingProfile);
    j["test_profile"] = profileToJson(e.testProfile);
    j["ga"] = {{"population_size", g.populationSize},
               {"trials_per_evaluation", g.trialsPerEvaluation},
               {"common_layouts", g.commonLayouts},
               {"generations", g.generations},
               {"selection", selectionName(g.selection)},
               {"baseline_rate", g.baselineRate},
               {"ranking_pressure", g.rankingPressure},
               {"elitism", g.elitism},
               {"elite_memory", g.eliteMemory},
               {"crossover_rate", g.crossoverRate},
               {"crossover_pair_homologs", g.crossoverPairHomologs},
               {"crossover_pair_variants", g.crossoverPairVariants},
               {"new_rules_per_generation", g.newRulesPerGeneration},
               {"operator_chance", g.operatorChance},
               {"shift_chance", g.shiftChance},
               {"screen_trials", g.screenTrials},
               {"operator_rates",
                {{"mutate", g.mutateRate},
                 {"creep", g.creepRate},
                 {"specialize", g.specializeRate},
                 {"generalize", g.generalizeRate},
                 {"cover", g.coverRate},
                 {"avoid", g.avoidRate},
                 {"merge", g.mergeRate}}},
               {"generalize_level", g.generalizeLevel},
               {"incubation", g.incubation},
               {"min_activity", g.minActivity},
               {"min_strength", g.minStrength},
               {"activity_update", g.activityUpdate},
               {"activity_decay", g.activityDecay},
               {"new_rule_activity", g.newRuleActivity},
               {"new_rule_penalty", g.newRulePenalty},
               {"delete_trigger", g.deleteTrigger},
               {"subsume_factor", g.subsumeFactor},
               {"max_rules", g.maxRules},
               {"seed_variant_mutations", g.seedVariantMutations},
               {"specialize_all_attributes", g.specializeAllAttributes},
               {"mutate_all_attributes", g.mutateAllAttributes},
               {"generation_mode", generationModeName(g.generationMode)},
               {"paired_parents", g.pairedParents},
               {"alpha", g.credit.alpha},
               {"beta", g.credit.beta},
               {"roulette_bias", g.interpreter.rouletteBias},
               {"specificity_bid", g.interpreter.specificityBid},
               {"tie_break", g.interpreter.episodeTieBreak ? "episode" : "step"}};
    j["protocol"] = {{"every", e.protocol.every},
                     {"candidates", e.protocol.candidates},
                     {"screen_trials", e.protocol.screenTrials},
                     {"final_trials", e.protocol.finalTrials}};
    j["seeds"] = e.seedFiles;
    if (!e.seedWeights.empty()) j["seed_weights"] = e.seedWeights;
    if (e.learner == LearnerKind::CmaesMlp) {
        // Only a reference run carries these, so SAMUEL's resolved experiments read as before.
        const ReferenceSettings& s = e.reference;
        j["learner"] = "cmaes-mlp";
        j["reference"] = {{"inputs", s.inputs == PolicyInputs::Virtual ? "virtual" : "ring"},
                          {"hidden", s.hidden},
                          {"population", s.population},
                          {"sigma0", s.sigma0},
                          {"trials", s.trialsPerEvaluation},
                          {"redraw_every", s.redrawEvery},
                          {"generations", s.generations},
                          {"episodes", s.episodes}};
    }
    return j;
}

Experiment loadExperiment(const std::filesystem::path& path) {
    const nlohmann::json j = readJsonFile(path);
    ConfigErrors errors;
    Experiment e = experimentFromJson(j, path.parent_path(), errors);
    if (!errors.empty()) throw std::runtime_error(errors.join(path.string()));
    return e;
}

}  // namespace samuel::core
