// The optional sections of an experiment: the reference learner's, the Lamarckian polish's and
// the kept best's.
#include "core/learn/run/experiment_sections.h"

#include <nlohmann/json.hpp>

#include "core/config_keys.h"

namespace samuel::core {

namespace {

// clang-format off
const KeyTable<ReferenceSettings> kReferenceKeys = {
    choiceKey<ReferenceSettings>("inputs", SAMUEL_FIELD(inputs),
                                 std::vector<std::pair<std::string, PolicyInputs>>{
                                     {"virtual", PolicyInputs::Virtual},
                                     {"ring", PolicyInputs::Ring}}),
    integerKey<ReferenceSettings>("hidden", SAMUEL_FIELD(hidden), 1, 256),
    integerKey<ReferenceSettings>("population", SAMUEL_FIELD(population), 0, 10000),
    numberKey<ReferenceSettings>("sigma0", SAMUEL_FIELD(sigma0), 1e-6, 100),
    integerKey<ReferenceSettings>("trials", SAMUEL_FIELD(trialsPerEvaluation), 1, 100000),
    integerKey<ReferenceSettings>("redraw_every", SAMUEL_FIELD(redrawEvery), 1, 1000000),
    integerKey<ReferenceSettings>("generations", SAMUEL_FIELD(generations), 0, 1000000),
    integerKey<ReferenceSettings>("episodes", SAMUEL_FIELD(episodes), 0, 2000000000),
};
// clang-format on

// clang-format off
const KeyTable<LamarckSettings> kLamarckKeys = {
    integerKey<LamarckSettings>("every", SAMUEL_FIELD(every), 0, 100000),
    integerKey<LamarckSettings>("from", SAMUEL_FIELD(from), -1, 100000),
    integerKey<LamarckSettings>("top", SAMUEL_FIELD(top), 1, 100000),
    integerKey<LamarckSettings>("pick", SAMUEL_FIELD(pick), 1, 100000),
    integerKey<LamarckSettings>("pick_trials", SAMUEL_FIELD(pickTrials), 1, 1000000),
    integerKey<LamarckSettings>("episodes", SAMUEL_FIELD(episodes), 0, 2000000000),
    integerKey<LamarckSettings>("population", SAMUEL_FIELD(population), 4, 10000),
    integerKey<LamarckSettings>("trials", SAMUEL_FIELD(trials), 1, 100000),
    numberKey<LamarckSettings>("sigma0", SAMUEL_FIELD(sigma0), 0.01, 100),
    integerKey<LamarckSettings>("checkpoints", SAMUEL_FIELD(checkpoints), 0, 1000),
    integerKey<LamarckSettings>("validation_trials", SAMUEL_FIELD(validationTrials), 1, 1000000),
    integerKey<LamarckSettings>("final_trials", SAMUEL_FIELD(finalTrials), 1, 1000000),
    choiceKey<LamarckSettings>("link", SAMUEL_FIELD(linking),
                               std::vector<std::pair<std::string, GeneLinking>>{
                                   {"equal", GeneLinking::Equal},
                                   {"mirror", GeneLinking::Mirror},
                                   {"none", GeneLinking::None}}),
};
// clang-format on

// clang-format off
const KeyTable<KeepSettings> kKeepKeys = {
    integerKey<KeepSettings>("pool", SAMUEL_FIELD(pool), 0, 1000),
    integerKey<KeepSettings>("challengers", SAMUEL_FIELD(challengers), 1, 1000),
    integerKey<KeepSettings>("trials", SAMUEL_FIELD(trials), 1, 100000),
    integerKey<KeepSettings>("first_trials", SAMUEL_FIELD(firstTrials), 1, 1000000),
    numberKey<KeepSettings>("confidence", SAMUEL_FIELD(confidence), 0.5, 0.999999),
};
// clang-format on

}  // namespace

void readReference(ConfigReader& parent, ReferenceSettings& s) {
    ConfigReader r(parent.object("reference"), "reference", parent.errors());
    readKeys(r, kReferenceKeys, s);
    if (s.population == 1 || s.population == 2 || s.population == 3)
        parent.errors().messages.push_back(
            "key 'reference.population': CMA-ES needs at least 4 (or 0 for its default)");
}

nlohmann::json referenceToJson(const ReferenceSettings& s) {
    return writeKeys(kReferenceKeys, s);
}

void readLamarck(ConfigReader& parent, LamarckSettings& s) {
    ConfigReader r(parent.object("polish"), "polish", parent.errors());
    readKeys(r, kLamarckKeys, s);
}

nlohmann::json lamarckToJson(const LamarckSettings& s) {
    return writeKeys(kLamarckKeys, s);
}

void readKeep(ConfigReader& parent, KeepSettings& s) {
    ConfigReader r(parent.object("keep"), "keep", parent.errors());
    readKeys(r, kKeepKeys, s);
}

nlohmann::json keepToJson(const KeepSettings& s) {
    return writeKeys(kKeepKeys, s);
}

}  // namespace samuel::core
