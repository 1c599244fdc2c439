// samuel: the command-line face of Samuel Studio (learn, test, check, layout, bench).
#include <exception>
#include <iostream>
#include <map>
#include <string>

#include "app/cli/commands.h"
#include "core/allocator.h"
#include "core/resources.h"

int main(int argc, char** argv) {
    samuel::core::keepFreedMemory();  // before any thread: episodes reuse freed pages
    using namespace samuel::app::cli;
    CLI::App app{"samuel: learn robot behaviours with SAMUEL's genetic algorithm"};
    // The data folder too: it says whether an installed program found its installed data.
    app.set_version_flag("--version", std::string("samuel ") + SAMUEL_VERSION +
                                          "\ndata: " + samuel::core::resourceDir().string());
    app.require_subcommand(1);
    // Every option's help shows its default (subcommands inherit this).
    app.option_defaults()->always_capture_default();
    std::map<CLI::App*, Action> actions;
    auto add = [&](Action (*reg)(CLI::App&)) {
        Action a = reg(app);
        actions[app.get_subcommands({}).back()] = std::move(a);
    };
    add(addLearn);
    add(addCheck);
    add(addTest);
    add(addReplay);
    add(addLayout);
    add(addPolish);
    add(addBench);
    add(addSweep);
    add(addDistill);
#ifdef SAMUEL_HAVE_ROBOTLINK
    add(addDeploy);
    add(addRobot);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    for (auto& [sub, action] : actions) {
        if (sub->parsed()) {
            try {
                return action();
            } catch (const std::exception& e) {
                std::cerr << "samuel " << sub->get_name() << ": " << e.what() << "\n";
                return 1;
            }
        }
    }
    return 2;
}
