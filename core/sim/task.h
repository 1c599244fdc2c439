#pragma once
/// The task of spec §4: room, start, goal, time limit, obstacle generator and payoff.
/// All distances in inches, angles in degrees (the paper's units).

namespace samuel::core {

/// Parameters of the obstacle generator (spec §4).
struct ObstacleSpec {
    int minPerRegion = 1;          ///< boxes per region, lower bound
    int maxPerRegion = 2;          ///< boxes per region, upper bound
    double smallSide = 18.0;       ///< side of a small box, in
    double largeSide = 30.0;       ///< side of a large box, in
    double largeChance = 0.5;      ///< probability that a box is large
    double quarterOverlap = 0.05;  ///< quarters extend this fraction of the side past the middle
    double centreFraction = 0.40;  ///< the centre region spans this fraction of each side
    double clearance = 18.5;       ///< free distance from box to start/goal centre, in
    int maxAttempts = 200;         ///< placement attempts per box before re-drawing the region
};

/// Performance measure (spec §4): success 1 - successWeight*steps/maxSteps, timeout
/// timeoutWeight*max(0, 1 - d_final/d_initial), collision collisionPayoff.
struct PayoffSpec {
    double successBase = 1.0;
    double successStepWeight = 0.5;
    double timeoutWeight = 0.4;
    double collisionPayoff = 0.0;
};

/// The whole task definition, with the spec's defaults.
struct Task {
    double roomWidth = 360.0;   ///< x extent, in (30 ft)
    double roomHeight = 288.0;  ///< y extent, in (24 ft)
    double startX = 72.0;       ///< 6 ft from the west wall
    double startY = 144.0;
    double startHeading = 0.0;  ///< degrees, 0 = east
    double goalX = 288.0;       ///< 6 ft from the east wall
    double goalY = 144.0;
    double goalRadius = 18.0;
    int maxSteps = 80;            ///< decision steps at 1 Hz
    double decisionPeriod = 1.0;  ///< s
    double robotRadius = 9.25;    ///< in
    double maxSpeed = 5.0;        ///< in/s
    double minSpeed = -1.0;       ///< in/s
    double maxTurn = 40.0;        ///< deg/s
    ObstacleSpec obstacles;
    PayoffSpec payoff;
};

}  // namespace samuel::core
