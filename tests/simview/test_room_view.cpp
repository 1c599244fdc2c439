// The room view draws the robot and the boxes where their coordinates say.
#include <QtTest>

#include "core/sim/units.h"
#include "simview/room_view.h"

using namespace samuel;

namespace {
bool near(QColor a, QColor b, int tol = 40) {
    return std::abs(a.red() - b.red()) < tol && std::abs(a.green() - b.green()) < tol &&
           std::abs(a.blue() - b.blue()) < tol;
}
}  // namespace

class TestRoomView : public QObject {
    Q_OBJECT
private slots:
    void drawsRobotAndBoxWhereTheyAre() {
        core::Task task;
        core::Layout layout;
        layout.boxes.push_back({250, 80, 30});
        simview::RoomSnapshot s = simview::snapshotOfLayout(task, layout);
        s.robot = {120, 200, core::units::degToRad(90)};
        simview::RoomView view;
        const QSize size(800, 640);
        view.resize(size);
        view.setShowSonar(false);
        view.setShowIr(false);
        view.setSnapshot(s);
        const QImage img = view.render(size);
        const QPointF box = view.toWidget(250, 80);
        const QPointF robot = view.toWidget(120 - 5, 200);  // beside the white heading line
        const QPointF floor = view.toWidget(60, 60);
        QVERIFY2(near(img.pixelColor(box.toPoint()), QColor(150, 112, 78)),
                 "box colour at the box's centre");
        QVERIFY2(near(img.pixelColor(robot.toPoint()), QColor(40, 96, 190), 70),
                 "robot colour at the robot");
        QVERIFY(!near(img.pixelColor(floor.toPoint()), QColor(150, 112, 78)));
        // Moving the robot moves its pixels: its old place is now floor.
        s.robot = {300, 200, 0};
        view.setSnapshot(s);
        const QImage moved = view.render(size);
        QVERIFY(!near(moved.pixelColor(robot.toPoint()), QColor(40, 96, 190), 70));
        QVERIFY(near(moved.pixelColor(view.toWidget(300, 205).toPoint()), QColor(40, 96, 190), 70));
    }

    void northIsUp() {
        simview::RoomView view;
        view.resize(800, 640);
        QVERIFY(view.toWidget(10, 280).y() < view.toWidget(10, 10).y());
        QVERIFY(view.toWidget(350, 10).x() > view.toWidget(10, 10).x());
    }

    void lightsTouchedTactileSegments() {
        core::Task task;
        simview::RoomSnapshot s = simview::snapshotOfLayout(task, {});
        s.robot = {180, 144, 0};
        s.tactile = 1u;  // segment 0: 0..18 degrees left of the heading
        simview::RoomView view;
        view.resize(800, 640);
        view.setSnapshot(s);
        const QImage img = view.render({800, 640});
        const double a = core::units::degToRad(9);
        const QPointF p = view.toWidget(180 + (task.robotRadius - 0.3) * std::cos(a),
                                        144 + (task.robotRadius - 0.3) * std::sin(a));
        QVERIFY2(near(img.pixelColor(p.toPoint()), QColor(230, 40, 30), 70), "lit segment is red");
    }
};

QTEST_MAIN(TestRoomView)
#include "test_room_view.moc"
