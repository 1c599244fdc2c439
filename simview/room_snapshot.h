#pragma once
/// What the room view paints: plain values copied out of a trace step, never live simulator
/// objects. Inches and radians, as in the core.

#include <array>
#include <cstdint>
#include <vector>

#include "core/sim/episode.h"
#include "core/sim/task.h"

namespace samuel::simview {

/// One frame of the room view.
struct RoomSnapshot {
    core::Task task;
    std::vector<core::Box> boxes;
    core::Pose robot;
    bool hasRobot = false;
    std::array<double, core::kRangeSensors> sonar{};
    std::array<double, core::kRangeSensors> ir{};
    bool hasReadings = false;
    std::uint32_t tactile = 0;
    std::vector<core::Pose> path;  ///< poses travelled so far, oldest first
};

/// The snapshot of a trace at `step` (clamped); step == steps.size() shows the final pose.
RoomSnapshot snapshotAt(const core::Task& task, const core::Trace& trace, int step);

/// A snapshot of an empty room with a layout and the robot at the start.
RoomSnapshot snapshotOfLayout(const core::Task& task, const core::Layout& layout);

}  // namespace samuel::simview
