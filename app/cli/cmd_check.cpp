// samuel check: rule files validated, errors as file:line:column; profiles and experiments
// (*.json) validated, errors naming the key.
#include <iostream>

#include "app/cli/commands.h"
#include "core/learn/run/experiment.h"
#include "core/rules/rule_text.h"
#include "core/sim/profile.h"

namespace samuel::app::cli {

namespace {

// A profile or an experiment file: true when it reads without an error.
bool checkJson(const std::string& f, bool quiet) {
    try {
        const bool experiment = f.ends_with(".experiment.json");
        std::string what;
        if (experiment) {
            const core::Experiment e = core::loadExperiment(f);
            what = "experiment, training profile '" + e.trainingProfile.name + "' (" +
                   std::to_string(e.trainingProfile.ranges.size()) + " keys drawn per episode)";
        } else {
            const core::Profile p = core::loadProfile(f);
            what = "profile '" + p.name + "', " + std::to_string(p.ranges.size()) +
                   " keys drawn per episode";
        }
        if (!quiet) std::cout << f << ": ok, " << what << "\n";
        return true;
    } catch (const std::exception& ex) {
        std::cerr << ex.what() << "\n";
        return false;
    }
}

}  // namespace

Action addCheck(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "check",
        "Validate rule files (errors as file:line:column), profiles and experiments (*.json)");
    auto files = std::make_shared<std::vector<std::string>>();
    auto quiet = std::make_shared<bool>(false);
    cmd->add_option("files", *files, "Rule files, profiles, *.experiment.json")->required();
    cmd->add_flag("-q,--quiet", *quiet, "Do not print warnings");
    return [=]() {
        int bad = 0;
        for (const auto& f : *files) {
            if (f.ends_with(".json")) {
                bad += checkJson(f, *quiet) ? 0 : 1;
                continue;
            }
            const core::ParseResult r = core::parseRuleFile(f);
            for (const auto& d : r.diagnostics)
                if (!d.warning || !*quiet) std::cerr << d.format(f) << "\n";
            if (!r.ok()) {
                ++bad;
            } else if (!*quiet) {
                std::cout << f << ": ok, " << r.ruleSet.rules.size() << " rules\n";
            }
        }
        return bad ? 1 : 0;
    };
}

}  // namespace samuel::app::cli
