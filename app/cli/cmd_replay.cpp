#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "learn/experiment.h"
#include "learn/trials.h"
#include "rules/rule_text.h"
#include "sim/baselines.h"
#include "sim/units.h"

namespace samuel::app::cli {

Action addReplay(CLI::App& app) {
    auto* cmd = app.add_subcommand("replay", "Run one trial and print every step");
    struct Opts {
        std::string rules;
        std::string controller;
        std::string experiment;
        std::string profile = "paper";
        std::uint64_t layoutSeed = 0;
        bool json = false;
    };
    auto o = std::make_shared<Opts>();
    auto* rulesOpt = cmd->add_option("--rules", o->rules, "Rule file");
    cmd->add_option("--controller", o->controller, "A hand-coded baseline instead of rules")
        ->excludes(rulesOpt);
    cmd->add_option("--layout-seed", o->layoutSeed,
                    "Layout seed (as printed by samuel test --json)")
        ->required();
    auto* profileOpt = cmd->add_option("--profile", o->profile, "Profile name or JSON file");
    cmd->add_option("--experiment", o->experiment,
                    "Take the task, the interpreter settings and (without --profile) the test "
                    "profile from this experiment");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    return [=]() {
        if (o->rules.empty() == o->controller.empty())
            throw std::runtime_error("give --rules FILE or --controller NAME");
        auto baseline = o->controller.empty() ? nullptr : core::makeBaseline(o->controller);
        if (!o->controller.empty() && !baseline)
            throw std::runtime_error("unknown controller '" + o->controller +
                                     "'; known: " + core::baselineNameList());
        const core::RuleSet rs = o->rules.empty() ? core::RuleSet{} : core::loadRuleSet(o->rules);
        core::Task task;
        core::InterpreterOptions interpreter;
        std::string profileName = o->profile;
        if (!o->experiment.empty()) {
            const core::Experiment e = core::loadExperiment(o->experiment);
            task = e.task;
            interpreter = e.ga.interpreter;
            if (profileOpt->count() == 0) profileName = e.testProfileName;
        }
        const core::Profile profile = core::loadProfile(profileName);
        core::TrialSeeds seeds;
        seeds.layout = o->layoutSeed;
        seeds.noise = core::deriveSeed(seeds.layout, core::Stream::Noise);
        seeds.decision = core::deriveSeed(seeds.layout, core::Stream::Decision);
        core::Trace trace;
        if (baseline)
            core::runEpisode(task, profile, core::generateLayout(task, seeds.layout), *baseline,
                             seeds.noise, seeds.decision, &trace);
        else
            core::runTrial(rs, task, profile, seeds, interpreter, &trace);
        const auto& names = core::defaultAttributes().attrs;
        if (o->json) {
            nlohmann::json steps = nlohmann::json::array();
            for (const auto& s : trace.steps) {
                nlohmann::json sensors;
                for (std::size_t a = 0; a < core::kAttrCount; ++a)
                    sensors[std::string(names[a].name)] = s.sensors[a];
                steps.push_back({{"step", s.step},
                                 {"x", s.truePose.x},
                                 {"y", s.truePose.y},
                                 {"heading_deg", core::units::radToDeg(s.truePose.theta)},
                                 {"sensors", sensors},
                                 {"speed", s.decision.action.speed},
                                 {"turn", s.decision.action.turn},
                                 {"speed_rule", s.decision.speedRule},
                                 {"turn_rule", s.decision.turnRule},
                                 {"partial", s.decision.match == core::MatchKind::Partial}});
            }
            std::cout << nlohmann::json{{"outcome", core::outcomeName(trace.result.outcome)},
                                        {"steps", trace.result.steps},
                                        {"payoff", trace.result.payoff},
                                        {"trace", steps}}
                             .dump(2)
                      << "\n";
            return 0;
        }
        std::cout << std::fixed << std::setprecision(1);
        for (const auto& s : trace.steps) {
            std::cout << std::setw(2) << s.step << "  (" << std::setw(5) << s.truePose.x << ", "
                      << std::setw(5) << s.truePose.y << ") hd " << std::setw(6)
                      << core::units::radToDeg(s.truePose.theta);
            // Short labels that stay distinct (sonar groups bare, IR groups with _ir).
            static const char* const kLabel[core::kAttrCount] = {
                "fwd",     "left",     "rear", "right", "fwd_ir", "left_ir",
                "rear_ir", "right_ir", "time", "speed", "range",  "bearing"};
            for (std::size_t a = 0; a < core::kAttrCount; ++a)
                std::cout << " " << kLabel[a] << "=" << s.sensors[a];
            std::cout << " -> speed " << s.decision.action.speed << " turn "
                      << s.decision.action.turn;
            if (!baseline)
                std::cout << " rules " << s.decision.speedRule << "/" << s.decision.turnRule
                          << (s.decision.match == core::MatchKind::Partial ? " partial" : "");
            std::cout << "\n";
        }
        std::cout << core::outcomeName(trace.result.outcome) << " after " << trace.result.steps
                  << " steps, payoff " << std::setprecision(3) << trace.result.payoff << "\n";
        return 0;
    };
}

}  // namespace samuel::app::cli
