// The experiment file format: one key table per section, read and written.
#include "core/learn/run/experiment.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/config_keys.h"
#include "core/learn/run/experiment_sections.h"
#include "core/resources.h"

namespace samuel::core {

namespace {

// Every key of an experiment, once: these tables read (with their ranges and the reader's
// messages) and write the file. Checks across keys follow the tables.
// clang-format off
const KeyTable<ObstacleSpec> kObstacleKeys = {
    integerKey<ObstacleSpec>("min_per_region", SAMUEL_FIELD(minPerRegion), 0, 10),
    integerKey<ObstacleSpec>("max_per_region", SAMUEL_FIELD(maxPerRegion), 0, 10),
    numberKey<ObstacleSpec>("small_side_in", SAMUEL_FIELD(smallSide), 1, 1000),
    numberKey<ObstacleSpec>("large_side_in", SAMUEL_FIELD(largeSide), 1, 1000),
    numberKey<ObstacleSpec>("large_chance", SAMUEL_FIELD(largeChance), 0, 1),
    numberKey<ObstacleSpec>("clearance_in", SAMUEL_FIELD(clearance), 0, 1000),
    numberKey<ObstacleSpec>("quarter_overlap", SAMUEL_FIELD(quarterOverlap), 0, 0.5),
    numberKey<ObstacleSpec>("centre_fraction", SAMUEL_FIELD(centreFraction), 0.05, 1),
};
// clang-format on

// clang-format off
const KeyTable<PayoffSpec> kPayoffKeys = {
    numberKey<PayoffSpec>("success_base", SAMUEL_FIELD(successBase), 0, 10),
    numberKey<PayoffSpec>("success_step_weight", SAMUEL_FIELD(successStepWeight), 0, 10),
    numberKey<PayoffSpec>("timeout_weight", SAMUEL_FIELD(timeoutWeight), 0, 10),
    numberKey<PayoffSpec>("collision_payoff", SAMUEL_FIELD(collisionPayoff), -10, 10),
};
// clang-format on

// clang-format off
const KeyTable<Task> kTaskKeys = {
    numberKey<Task>("room_width_in", SAMUEL_FIELD(roomWidth), 60, 10000),
    numberKey<Task>("room_height_in", SAMUEL_FIELD(roomHeight), 60, 10000),
    numberKey<Task>("start_x_in", SAMUEL_FIELD(startX), 0, 10000),
    numberKey<Task>("start_y_in", SAMUEL_FIELD(startY), 0, 10000),
    numberKey<Task>("start_heading_deg", SAMUEL_FIELD(startHeading), -180, 180),
    numberKey<Task>("goal_x_in", SAMUEL_FIELD(goalX), 0, 10000),
    numberKey<Task>("goal_y_in", SAMUEL_FIELD(goalY), 0, 10000),
    numberKey<Task>("goal_radius_in", SAMUEL_FIELD(goalRadius), 1, 1000),
    integerKey<Task>("max_steps", SAMUEL_FIELD(maxSteps), 1, 10000),
    numberKey<Task>("robot_radius_in", SAMUEL_FIELD(robotRadius), 1, 100),
    objectKey<Task>("obstacles", kObstacleKeys, SAMUEL_FIELD(obstacles)),
    objectKey<Task>("payoff", kPayoffKeys, SAMUEL_FIELD(payoff)),
};
// clang-format on

// clang-format off
const KeyTable<GaSettings> kOperatorRateKeys = {
    numberKey<GaSettings>("mutate", SAMUEL_FIELD(mutateRate), 0, 100),
    numberKey<GaSettings>("creep", SAMUEL_FIELD(creepRate), 0, 100),
    numberKey<GaSettings>("specialize", SAMUEL_FIELD(specializeRate), 0, 100),
    numberKey<GaSettings>("generalize", SAMUEL_FIELD(generalizeRate), 0, 100),
    numberKey<GaSettings>("cover", SAMUEL_FIELD(coverRate), 0, 100),
    numberKey<GaSettings>("avoid", SAMUEL_FIELD(avoidRate), 0, 100),
    numberKey<GaSettings>("merge", SAMUEL_FIELD(mergeRate), 0, 100),
};
// clang-format on

// clang-format off
const KeyTable<GaSettings> kGaKeys = {
    integerKey<GaSettings>("population_size", SAMUEL_FIELD(populationSize), 2, 100000),
    integerKey<GaSettings>("trials_per_evaluation", SAMUEL_FIELD(trialsPerEvaluation), 1, 100000),
    booleanKey<GaSettings>("common_layouts", SAMUEL_FIELD(commonLayouts)),
    integerKey<GaSettings>("generations", SAMUEL_FIELD(generations), 0, 100000),
    choiceKey<GaSettings>("selection", SAMUEL_FIELD(selection),
                          std::vector<std::pair<std::string, Selection>>{
                              {"proportional", Selection::Proportional},
                              {"ranking", Selection::Ranking}}),
    numberKey<GaSettings>("baseline_rate", SAMUEL_FIELD(baselineRate), 0, 1),
    numberKey<GaSettings>("ranking_pressure", SAMUEL_FIELD(rankingPressure), 1, 2),
    integerKey<GaSettings>("elitism", SAMUEL_FIELD(elitism), 0, 1000),
    booleanKey<GaSettings>("elite_memory", SAMUEL_FIELD(eliteMemory)),
    numberKey<GaSettings>("crossover_rate", SAMUEL_FIELD(crossoverRate), 0, 1),
    booleanKey<GaSettings>("crossover_pair_homologs", SAMUEL_FIELD(crossoverPairHomologs)),
    booleanKey<GaSettings>("crossover_pair_variants", SAMUEL_FIELD(crossoverPairVariants)),
    integerKey<GaSettings>("new_rules_per_generation", SAMUEL_FIELD(newRulesPerGeneration), 0, 100),
    numberKey<GaSettings>("operator_chance", SAMUEL_FIELD(operatorChance), 0, 1),
    numberKey<GaSettings>("shift_chance", SAMUEL_FIELD(shiftChance), 0, 1),
    integerKey<GaSettings>("screen_trials", SAMUEL_FIELD(screenTrials), 0, 100000),
    objectKey<GaSettings>("operator_rates", kOperatorRateKeys, [](GaSettings& g) -> GaSettings& { return g; }),
    numberKey<GaSettings>("generalize_level", SAMUEL_FIELD(generalizeLevel), 0, 4),
    integerKey<GaSettings>("incubation", SAMUEL_FIELD(incubation), 0, 1000),
    numberKey<GaSettings>("min_activity", SAMUEL_FIELD(minActivity), 0, 1),
    numberKey<GaSettings>("min_strength", SAMUEL_FIELD(minStrength), -10, 10),
    numberKey<GaSettings>("activity_update", SAMUEL_FIELD(activityUpdate), 0, 1),
    numberKey<GaSettings>("activity_decay", SAMUEL_FIELD(activityDecay), 0, 1),
    numberKey<GaSettings>("new_rule_activity", SAMUEL_FIELD(newRuleActivity), 0, 1),
    numberKey<GaSettings>("new_rule_penalty", SAMUEL_FIELD(newRulePenalty), -1, 1),
    numberKey<GaSettings>("delete_trigger", SAMUEL_FIELD(deleteTrigger), 0, 1),
    numberKey<GaSettings>("subsume_factor", SAMUEL_FIELD(subsumeFactor), 0, 100),
    integerKey<GaSettings>("max_rules", SAMUEL_FIELD(maxRules), 1, 100000),
    integerKey<GaSettings>("seed_variant_mutations", SAMUEL_FIELD(seedVariantMutations), 0, 100),
    booleanKey<GaSettings>("specialize_all_attributes", SAMUEL_FIELD(specializeAllAttributes)),
    booleanKey<GaSettings>("mutate_all_attributes", SAMUEL_FIELD(mutateAllAttributes)),
    choiceKey<GaSettings>("generation_mode", SAMUEL_FIELD(generationMode),
                          std::vector<std::pair<std::string, GenerationMode>>{
                              {"single", GenerationMode::Single},
                              {"four_phase", GenerationMode::FourPhase}}),
    integerKey<GaSettings>("experience_trials", SAMUEL_FIELD(experienceTrials), 0, 100000),
    booleanKey<GaSettings>("paired_parents", SAMUEL_FIELD(pairedParents)),
    numberKey<GaSettings>("alpha", SAMUEL_FIELD(credit.alpha), 0, 1),
    numberKey<GaSettings>("beta", SAMUEL_FIELD(credit.beta), 0, 100),
    numberKey<GaSettings>("credit_prior", SAMUEL_FIELD(credit.prior), 0, 1e6),
    numberKey<GaSettings>("roulette_bias", SAMUEL_FIELD(interpreter.rouletteBias), 0, 100),
    numberKey<GaSettings>("explore", SAMUEL_FIELD(explore), 0, 100),
    numberKey<GaSettings>("specificity_bid", SAMUEL_FIELD(interpreter.specificityBid), 0, 100),
    choiceKey<GaSettings>("tie_break", SAMUEL_FIELD(interpreter.episodeTieBreak),
                          std::vector<std::pair<std::string, bool>>{{"step", false},
                                                                    {"episode", true}}),
};
// clang-format on

// clang-format off
const KeyTable<ProtocolSettings> kProtocolKeys = {
    integerKey<ProtocolSettings>("every", SAMUEL_FIELD(every), 1, 100000),
    integerKey<ProtocolSettings>("candidates", SAMUEL_FIELD(candidates), 1, 100000),
    integerKey<ProtocolSettings>("screen_trials", SAMUEL_FIELD(screenTrials), 1, 1000000),
    integerKey<ProtocolSettings>("final_trials", SAMUEL_FIELD(finalTrials), 1, 1000000),
};
// clang-format on

void readTask(ConfigReader& parent, Task& t) {
    ConfigReader r(parent.object("task"), "task", parent.errors());
    readKeys(r, kTaskKeys, t);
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
    readKeys(r, kGaKeys, g);
    if (g.elitism >= g.populationSize)
        parent.errors().messages.push_back("key 'ga.elitism': must be below population_size");
}

void readProtocol(ConfigReader& parent, ProtocolSettings& p) {
    ConfigReader r(parent.object("protocol"), "protocol", parent.errors());
    readKeys(r, kProtocolKeys, p);
}

// A profile key: a shipped name, a path relative to the experiment, or an inline object.
void readProfile(ConfigReader& r, const nlohmann::json& j, const char* key,
                 const std::filesystem::path& baseDir, std::string& name, Profile& out) {
    ConfigErrors& errors = r.errors();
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
}

// The seed files (relative to the experiment's folder, else the resources) and their weights.
void readSeeds(ConfigReader& r, const std::filesystem::path& baseDir, Experiment& e) {
    ConfigErrors& errors = r.errors();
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
        // Absolute: a run directory's experiment.json and checkpoint must name the same files
        // from wherever they are read later.
        e.seedFiles.push_back(std::filesystem::absolute(p).lexically_normal().string());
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
    readProfile(r, j, "training_profile", baseDir, e.trainingProfileName, e.trainingProfile);
    readProfile(r, j, "test_profile", baseDir, e.testProfileName, e.testProfile);
    e.transferProfileName = "reality";  // without the key, transfer is measured there
    if (!(r.has("transfer_profile") && j.at("transfer_profile") == ""))
        readProfile(r, j, "transfer_profile", baseDir, e.transferProfileName, e.transferProfile);
    else
        e.transferProfileName.clear();
    readLamarck(r, e.polish);
    readKeep(r, e.keep);
    readSeeds(r, baseDir, e);
    r.finish();
    return e;
}

nlohmann::json experimentToJson(const Experiment& e) {
    nlohmann::json j;
    j["name"] = e.name;
    j["master_seed"] = e.masterSeed;
    j["task"] = writeKeys(kTaskKeys, e.task);
    j["training_profile"] = profileToJson(e.trainingProfile);
    j["test_profile"] = profileToJson(e.testProfile);
    j["ga"] = writeKeys(kGaKeys, e.ga);
    j["protocol"] = writeKeys(kProtocolKeys, e.protocol);
    j["transfer_profile"] =
        e.transferProfileName.empty() ? nlohmann::json("") : profileToJson(e.transferProfile);
    if (e.polish.every > 0) j["polish"] = lamarckToJson(e.polish);
    if (e.keep.pool > 0) j["keep"] = keepToJson(e.keep);
    j["seeds"] = e.seedFiles;
    if (!e.seedWeights.empty()) j["seed_weights"] = e.seedWeights;
    if (e.learner == LearnerKind::CmaesMlp) {
        // Only a reference run carries these, so SAMUEL's resolved experiments read as before.
        j["learner"] = "cmaes-mlp";
        j["reference"] = referenceToJson(e.reference);
    }
    return j;
}

}  // namespace samuel::core
