// samuel check: rule files validated, errors as file:line:column.
#include <iostream>

#include "app/cli/commands.h"
#include "core/rules/rule_text.h"

namespace samuel::app::cli {

Action addCheck(CLI::App& app) {
    auto* cmd = app.add_subcommand("check", "Validate rule files (errors as file:line:column)");
    auto files = std::make_shared<std::vector<std::string>>();
    auto quiet = std::make_shared<bool>(false);
    cmd->add_option("files", *files, "Rule files")->required();
    cmd->add_flag("-q,--quiet", *quiet, "Do not print warnings");
    return [=]() {
        int bad = 0;
        for (const auto& f : *files) {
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
