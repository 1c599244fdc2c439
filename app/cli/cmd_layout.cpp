// samuel layout: the obstacle layout of a layout seed.
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/cli/commands.h"
#include "core/sim/layout.h"

namespace samuel::app::cli {

Action addLayout(CLI::App& app) {
    auto* cmd = app.add_subcommand("layout", "Print the obstacle layout of a layout seed");
    auto seed = std::make_shared<std::uint64_t>(0);
    auto json = std::make_shared<bool>(false);
    cmd->add_option("--seed", *seed, "Layout seed (64-bit)")->required();
    cmd->add_flag("--json", *json, "Print one JSON object");
    return [=]() {
        const core::Task task;
        const core::Layout layout = core::generateLayout(task, *seed);
        if (*json) {
            nlohmann::json boxes = nlohmann::json::array();
            for (const auto& b : layout.boxes)
                boxes.push_back({{"x", b.cx}, {"y", b.cy}, {"side", b.side}, {"region", b.region}});
            nlohmann::json j = {
                {"seed", layout.seed},
                {"units", "in"},
                {"room", {{"width", task.roomWidth}, {"height", task.roomHeight}}},
                {"start",
                 {{"x", task.startX}, {"y", task.startY}, {"heading_deg", task.startHeading}}},
                {"goal", {{"x", task.goalX}, {"y", task.goalY}}},
                {"goal_radius", task.goalRadius},
                {"boxes", boxes}};
            std::cout << j.dump(2) << "\n";
        } else {
            std::cout << "layout " << layout.seed << ": room " << task.roomWidth << " x "
                      << task.roomHeight << " in, start (" << task.startX << ", " << task.startY
                      << "), goal (" << task.goalX << ", " << task.goalY << ") radius "
                      << task.goalRadius << "\n";
            for (const auto& b : layout.boxes)
                std::cout << "  box at (" << b.cx << ", " << b.cy << ") side " << b.side << "\n";
        }
        return 0;
    };
}

}  // namespace samuel::app::cli
