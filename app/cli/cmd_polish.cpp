// samuel polish: move a rule set's numbers together with an evolution strategy (spec §6a).
#include <atomic>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "app/cli/commands.h"
#include "app/cli/interrupt.h"
#include "core/learn/polish/polish.h"
#include "core/learn/run/experiment.h"
#include "core/resources.h"
#include "core/sim/profile.h"

namespace samuel::app::cli {

namespace {
struct PolishOpts {
    std::string rules, out, experiment, profile, fitness = "success", algorithm = "cmaes",
                                                 link = "equal";
    core::PolishSettings s;
    int threads = 0;
    bool json = false, unlink = false;
};

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

int runPolish(PolishOpts& o) {
    const std::string path = o.experiment.empty()
                                 ? core::resourcePath("experiments/paper.experiment.json").string()
                                 : o.experiment;
    core::Experiment e = core::loadExperiment(path);
    if (!o.profile.empty()) e.trainingProfile = e.testProfile = core::loadProfile(o.profile);
    o.s.fitness =
        o.fitness == "success" ? core::PolishFitness::Success : core::PolishFitness::Payoff;
    o.s.algorithm =
        o.algorithm == "xnes" ? core::PolishAlgorithm::Xnes : core::PolishAlgorithm::Cmaes;
    o.s.linking = o.unlink || o.link == "none" ? core::GeneLinking::None
                  : o.link == "mirror"         ? core::GeneLinking::Mirror
                                               : core::GeneLinking::Equal;
    const std::string text = readText(o.rules);
    // Ctrl-C stops the search; the best so far is compared and written. A second one kills.
    std::atomic<bool>& stopPolish = catchInterrupts();
    auto progress = [](const core::PolishProgress& p) { std::cerr << core::describe(p) << "\n"; };
    const core::PolishResult r =
        core::polishRuleText(text, e, o.s, o.threads, &stopPolish, progress);
    releaseInterrupts();
    std::ofstream(o.out, std::ios::binary) << r.text;
    const double before = r.inputFresh.successRate(), after = r.searchedFresh.successRate();
    if (o.json) {
        std::cout << nlohmann::json{{"genes", r.genes},
                                    {"iterations", r.iterations},
                                    {"episodes", r.episodes},
                                    {"fresh_trials", o.s.finalTrials},
                                    {"input_success", before},
                                    {"result_success", r.improved ? after : before},
                                    {"searched_success", after},
                                    {"improved", r.improved},
                                    {"cancelled", r.cancelled}}
                         .dump(2)
                  << "\n";
    } else {
        std::cout << std::fixed << std::setprecision(1) << o.rules << ": " << r.genes << " genes, "
                  << r.episodes << " episodes; fresh " << 100 * before << " % -> " << 100 * after
                  << " % (" << (r.improved ? "polished" : "kept the input") << ") -> " << o.out
                  << "\n";
    }
    return 0;
}
}  // namespace

Action addPolish(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "polish", "Move a rule set's numbers together (CMA-ES); only numbers change in the text");
    auto o = std::make_shared<PolishOpts>();
    cmd->add_option("--rules", o->rules, "Rule file to polish")->required();
    cmd->add_option("--out", o->out, "Where to write the result")->required();
    cmd->add_option("--episodes", o->s.episodes, "Training budget in episodes")
        ->check(CLI::Range(0LL, 1000000000LL));
    cmd->add_option("--experiment", o->experiment,
                    "Task, interpreter and profiles from this experiment (default: paper's)");
    cmd->add_option("--profile", o->profile, "Profile name or JSON file (training and test)");
    cmd->add_option("--seed", o->s.seed, "Seed of the layouts and the strategy");
    cmd->add_option("--threads", o->threads, "Worker threads (0 = all cores)");
    cmd->add_flag("--json", o->json, "Print one JSON object");
    auto* link =
        cmd->add_option("--link", o->link,
                        "Numbers moved as one: equal (of one attribute), mirror (also left/right "
                        "twins and bearing/turn up to sign) or none")
            ->check(CLI::IsMember({"equal", "mirror", "none"}));
    cmd->add_flag("--unlink", o->unlink, "One gene per number (--link none)")->excludes(link);
    cmd->add_option("--population", o->s.population,
                    "Candidates per iteration (0: 4 + 3 ln genes)");
    cmd->add_option("--trials", o->s.trialsPerCandidate, "Common layouts per candidate")
        ->check(CLI::Range(1, 100000));
    cmd->add_option("--sigma", o->s.sigma0, "Initial step size in grid steps");
    cmd->add_option("--fresh", o->s.finalTrials, "Fresh trials of the final comparison")
        ->check(CLI::Range(1, 1000000));
    cmd->add_option("--fitness", o->fitness, "payoff or success")
        ->check(CLI::IsMember({"payoff", "success"}));
    cmd->add_option("--algorithm", o->algorithm, "cmaes or xnes")
        ->check(CLI::IsMember({"cmaes", "xnes"}));
    return [o]() { return runPolish(*o); };
}

}  // namespace samuel::app::cli
