#pragma once
/// Sub-commands of the `samuel` command-line program.

#include <CLI/CLI.hpp>
#include <functional>

namespace samuel::app::cli {

/// Each sub-command registers its options and returns the action to run when chosen.
using Action = std::function<int()>;

/// `samuel layout`: print the layout of a seed.
Action addLayout(CLI::App& app);
/// `samuel check`: validate rule files.
Action addCheck(CLI::App& app);
/// `samuel test`: test a rule set on random trials.
Action addTest(CLI::App& app);
/// `samuel replay`: run one trial and print its trace.
Action addReplay(CLI::App& app);
/// `samuel learn`: run an experiment headless.
Action addLearn(CLI::App& app);
/// `samuel polish`: move a rule set's numbers together.
Action addPolish(CLI::App& app);
/// `samuel bench`: measure throughput on this machine.
Action addBench(CLI::App& app);
/// `samuel sweep`: run a plan of experiments.
Action addSweep(CLI::App& app);
/// `samuel distill`: a policy as an editable rule set.
Action addDistill(CLI::App& app);
#ifdef SAMUEL_HAVE_ROBOTLINK
/// `samuel deploy`: run a rule set on a robot over rosbridge (needs the Qt build).
Action addDeploy(CLI::App& app);
/// `samuel robot probe`: what a robot offers, and a robot file guessed from it.
Action addRobot(CLI::App& app);
#endif

}  // namespace samuel::app::cli
