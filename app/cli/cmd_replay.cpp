// samuel replay: one trial, step by step.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "app/cli/trial_subject.h"
#include "core/learn/measure/trials.h"
#include "core/rules/rule_text.h"
#include "core/sim/units.h"

namespace samuel::app::cli {

Action addReplay(CLI::App& app) {
    auto* cmd = app.add_subcommand("replay", "Run one trial and print every step");
    struct Opts {
        TrialSubjectOptions subject;
        std::uint64_t layoutSeed = 0;
        bool json = false;
    };
    auto o = std::make_shared<Opts>();
    addTrialSubjectOptions(cmd, o->subject);
    cmd->add_option("--layout-seed", o->layoutSeed,
                    "Layout seed (as printed by samuel test --json)")
        ->required();
    cmd->add_flag("--json", o->json, "Print one JSON object");
    return [=]() {
        const TrialSubject subject = resolveTrialSubject(o->subject);
        const bool baseline = !subject.controller.empty() || subject.policy.has_value();
        core::TrialSeeds seeds;
        seeds.layout = o->layoutSeed;
        seeds.noise = core::deriveSeed(seeds.layout, core::Stream::Noise);
        seeds.decision = core::deriveSeed(seeds.layout, core::Stream::Decision);
        core::Trace trace;
        subject.run(seeds, &trace);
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
