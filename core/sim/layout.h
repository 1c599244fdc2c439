#pragma once
/// Obstacle layouts: a pure function of a 64-bit layout seed and the task.

#include <cstdint>
#include <vector>

#include "core/sim/task.h"

namespace samuel::core {

/// An axis-aligned square box; centre and side in inches.
struct Box {
    double cx = 0;
    double cy = 0;
    double side = 0;
    int region = 0;  ///< which generator region placed it (0..4)

    double minX() const { return cx - side / 2; }
    double maxX() const { return cx + side / 2; }
    double minY() const { return cy - side / 2; }
    double maxY() const { return cy + side / 2; }
    bool operator==(const Box&) const = default;
};

/// An axis-aligned rectangle, inches.
struct Rect {
    double x0, y0, x1, y1;
};

/// One room configuration.
struct Layout {
    std::uint64_t seed = 0;
    std::vector<Box> boxes;
    bool operator==(const Layout&) const = default;
};

/// The five generator regions (NW, NE, SW, SE, centre) of spec §4.
std::vector<Rect> obstacleRegions(const Task& task);

/// Generates the layout of `seed`: one or two boxes per region, no overlaps, clear of start
/// and goal, all inside the room.
Layout generateLayout(const Task& task, std::uint64_t seed);

/// Distance from point (px, py) to the nearest point of box b (0 inside).
double distanceToBox(const Box& b, double px, double py);

/// True when the two boxes' interiors intersect.
bool boxesOverlap(const Box& a, const Box& b);

}  // namespace samuel::core
