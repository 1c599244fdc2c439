// Obstacle layouts: boxes in five overlapping regions, drawn from a seed.
#include "core/sim/layout.h"

#include <algorithm>
#include <cmath>

#include "core/random.h"

namespace samuel::core {

std::vector<Rect> obstacleRegions(const Task& task) {
    const double w = task.roomWidth;
    const double h = task.roomHeight;
    const double ox = task.obstacles.quarterOverlap * w;
    const double oy = task.obstacles.quarterOverlap * h;
    const double cx0 = (1.0 - task.obstacles.centreFraction) / 2.0;
    const double cx1 = 1.0 - cx0;
    return {
        {0, h / 2 - oy, w / 2 + ox, h},        // north-west
        {w / 2 - ox, h / 2 - oy, w, h},        // north-east
        {0, 0, w / 2 + ox, h / 2 + oy},        // south-west
        {w / 2 - ox, 0, w, h / 2 + oy},        // south-east
        {cx0 * w, cx0 * h, cx1 * w, cx1 * h},  // centre
    };
}

double distanceToBox(const Box& b, double px, double py) {
    const double dx = std::max({b.minX() - px, 0.0, px - b.maxX()});
    const double dy = std::max({b.minY() - py, 0.0, py - b.maxY()});
    return std::hypot(dx, dy);
}

bool boxesOverlap(const Box& a, const Box& b) {
    return a.minX() < b.maxX() && b.minX() < a.maxX() && a.minY() < b.maxY() && b.minY() < a.maxY();
}

namespace {

bool placeable(const Task& task, const Box& box, const std::vector<Box>& placed) {
    const double c = task.obstacles.clearance;
    if (distanceToBox(box, task.startX, task.startY) < c) return false;
    if (distanceToBox(box, task.goalX, task.goalY) < c) return false;
    return std::none_of(placed.begin(), placed.end(),
                        [&](const Box& other) { return boxesOverlap(box, other); });
}

}  // namespace

Layout generateLayout(const Task& task, std::uint64_t seed) {
    const auto regions = obstacleRegions(task);
    const ObstacleSpec& spec = task.obstacles;
    Rng rng(seed);
    Layout layout;
    layout.seed = seed;
    // A failed placement restarts the whole layout from the same stream, so the result is
    // still a pure function of the seed.
    for (;;) {
        layout.boxes.clear();
        bool ok = true;
        for (int r = 0; r < static_cast<int>(regions.size()) && ok; ++r) {
            const Rect& reg = regions[r];
            const int count = rng.between(spec.minPerRegion, spec.maxPerRegion);
            for (int k = 0; k < count && ok; ++k) {
                const double side = rng.chance(spec.largeChance) ? spec.largeSide : spec.smallSide;
                ok = false;
                for (int attempt = 0; attempt < spec.maxAttempts; ++attempt) {
                    Box box{rng.uniform(reg.x0 + side / 2, reg.x1 - side / 2),
                            rng.uniform(reg.y0 + side / 2, reg.y1 - side / 2), side, r};
                    if (placeable(task, box, layout.boxes)) {
                        layout.boxes.push_back(box);
                        ok = true;
                        break;
                    }
                }
            }
        }
        if (ok) return layout;
    }
}

}  // namespace samuel::core
