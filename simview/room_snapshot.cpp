// Room snapshots: what the room view paints at one step of a trace.
#include "simview/room_snapshot.h"

#include <algorithm>

#include "core/sim/units.h"

namespace samuel::simview {

RoomSnapshot snapshotOfLayout(const core::Task& task, const core::Layout& layout) {
    RoomSnapshot s;
    s.task = task;
    s.boxes = layout.boxes;
    s.robot = {task.startX, task.startY, core::units::degToRad(task.startHeading)};
    s.hasRobot = true;
    return s;
}

RoomSnapshot snapshotAt(const core::Task& task, const core::Trace& trace, int step) {
    RoomSnapshot s = snapshotOfLayout(task, trace.layout);
    const int n = static_cast<int>(trace.steps.size());
    step = std::clamp(step, 0, n);
    for (int k = 0; k < step && k < n; ++k) s.path.push_back(trace.steps[k].truePose);
    if (step < n) {
        const core::TraceStep& t = trace.steps[step];
        s.robot = t.truePose;
        s.sonar = t.raw.sonar;
        s.ir = t.raw.ir;
        s.tactile = t.raw.tactile;
        s.hasReadings = true;
    } else if (n > 0) {
        s.robot = trace.finalPose;
        s.tactile = trace.finalTactile;
    }
    s.path.push_back(s.robot);
    return s;
}

}  // namespace samuel::simview
