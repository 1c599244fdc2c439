// The room view: walls, boxes, robot, sensors and path, zoom and pan.
#include "simview/room_view.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <QWheelEvent>
#include <cmath>

#include "core/sim/layout.h"
#include "core/sim/sensors.h"
#include "core/sim/units.h"

namespace samuel::simview {

namespace {
constexpr double kMargin = 28;  // px around the room, room for the scale bar
const QColor kFloor(250, 248, 243);
const QColor kWall(60, 60, 66);
const QColor kBox(150, 112, 78);
const QColor kGoal(46, 160, 67);
const QColor kRobot(40, 96, 190);
const QColor kSonar(40, 96, 190, 60);
const QColor kIr(214, 60, 40, 150);
const QColor kPath(40, 96, 190, 150);
const QColor kTactile(230, 40, 30);
}  // namespace

RoomView::RoomView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(320, 200);  // the window must work from 1024×640 up
    setMouseTracking(false);
    setSnapshot(snapshotOfLayout(core::Task{}, core::Layout{}));
}

void RoomView::setSnapshot(const RoomSnapshot& s) {
    snapshot_ = s;
    update();
}

void RoomView::setShowSonar(bool on) {
    showSonar_ = on, update();
}
void RoomView::setShowIr(bool on) {
    showIr_ = on, update();
}
void RoomView::setShowPath(bool on) {
    showPath_ = on, update();
}
void RoomView::setShowRegions(bool on) {
    showRegions_ = on, update();
}

void RoomView::resetView() {
    zoom_ = 1.0;
    pan_ = {};
    update();
}

double RoomView::baseScale(const QSize& size) const {
    const auto& t = snapshot_.task;
    return std::min((size.width() - 2 * kMargin) / t.roomWidth,
                    (size.height() - 2 * kMargin) / t.roomHeight);
}

QTransform RoomView::transform(const QSize& size) const {
    // Room inches to pixels: y up in the room, down on screen; centred, then zoom and pan.
    const auto& t = snapshot_.task;
    const double s = baseScale(size) * zoom_;
    QTransform m;
    m.translate(size.width() / 2.0 + pan_.x(), size.height() / 2.0 + pan_.y());
    m.scale(s, -s);
    m.translate(-t.roomWidth / 2, -t.roomHeight / 2);
    return m;
}

QPointF RoomView::toWidget(double x, double y) const {
    return transform(size()).map(QPointF(x, y));
}

void RoomView::paintRoom(QPainter& p, const QSize& size) const {
    using core::units::degToRad;
    const RoomSnapshot& s = snapshot_;
    const core::Task& t = s.task;
    p.fillRect(QRect(QPoint(0, 0), size), QColor(232, 232, 236));
    p.setRenderHint(QPainter::Antialiasing);
    const QTransform m = transform(size);
    p.save();
    p.setTransform(m);
    const double px = 1.0 / (baseScale(size) * zoom_);  // one pixel in inches
    // Floor with a one-foot grid, then the walls.
    p.fillRect(QRectF(0, 0, t.roomWidth, t.roomHeight), kFloor);
    p.setPen(QPen(QColor(0, 0, 0, 18), px));
    for (double x = 12; x < t.roomWidth; x += 12)
        p.drawLine(QPointF(x, 0), QPointF(x, t.roomHeight));
    for (double y = 12; y < t.roomHeight; y += 12)
        p.drawLine(QPointF(0, y), QPointF(t.roomWidth, y));
    if (showRegions_) {
        p.setPen(QPen(QColor(120, 80, 200, 90), px, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        for (const core::Rect& r : core::obstacleRegions(t))
            p.drawRect(QRectF(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0));
    }
    p.setPen(QPen(kWall, 4 * px));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(0, 0, t.roomWidth, t.roomHeight));
    // Goal and its radius, start.
    p.setPen(QPen(kGoal, 1.5 * px, Qt::DashLine));
    p.setBrush(QColor(46, 160, 67, 40));
    p.drawEllipse(QPointF(t.goalX, t.goalY), t.goalRadius, t.goalRadius);
    p.setPen(QPen(kGoal, 2 * px));
    p.drawLine(QPointF(t.goalX - 5, t.goalY), QPointF(t.goalX + 5, t.goalY));
    p.drawLine(QPointF(t.goalX, t.goalY - 5), QPointF(t.goalX, t.goalY + 5));
    p.setPen(QPen(QColor(90, 90, 90), 1.5 * px));
    p.setBrush(Qt::NoBrush);
    p.drawRect(QRectF(t.startX - 6, t.startY - 6, 12, 12));
    // Boxes.
    p.setPen(QPen(kBox.darker(140), 1.5 * px));
    p.setBrush(kBox);
    for (const core::Box& b : s.boxes) p.drawRect(QRectF(b.minX(), b.minY(), b.side, b.side));
    // Path travelled.
    if (showPath_ && s.path.size() > 1) {
        QPainterPath path(QPointF(s.path[0].x, s.path[0].y));
        for (const auto& q : s.path) path.lineTo(q.x, q.y);
        p.setPen(QPen(kPath, 2 * px, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
    }
    if (s.hasRobot) {
        const core::Pose& r = s.robot;
        const double R = t.robotRadius;
        // Sensor readings as rays from the robot's skin to what they read.
        if (s.hasReadings) {
            for (int k = 0; k < core::kRangeSensors; ++k) {
                const double a = r.theta + degToRad(22.5 * k);
                const double c = std::cos(a), sn = std::sin(a);
                const QPointF skin(r.x + R * c, r.y + R * sn);
                if (showSonar_) {
                    const double d = R + s.sonar[k];
                    const bool echo = s.sonar[k] < core::kSonarMax;
                    // A thin wedge of the 22.5-degree cone, drawn as two edges and an arc tip.
                    p.setPen(QPen(echo ? kSonar : QColor(40, 96, 190, 25), px));
                    p.drawLine(skin, QPointF(r.x + d * c, r.y + d * sn));
                    if (echo) {
                        p.setPen(
                            QPen(QColor(40, 96, 190, 160), 3 * px, Qt::SolidLine, Qt::RoundCap));
                        const double h = degToRad(5);
                        p.drawLine(QPointF(r.x + d * std::cos(a - h), r.y + d * std::sin(a - h)),
                                   QPointF(r.x + d * std::cos(a + h), r.y + d * std::sin(a + h)));
                    }
                }
                if (showIr_ && s.ir[k] < core::kIrMax) {
                    const double d = R + s.ir[k];
                    p.setPen(QPen(kIr, 2.5 * px, Qt::SolidLine, Qt::RoundCap));
                    p.drawLine(skin, QPointF(r.x + d * c, r.y + d * sn));
                }
            }
        }
        p.setPen(QPen(kRobot.darker(150), 1.5 * px));
        p.setBrush(QColor(kRobot.red(), kRobot.green(), kRobot.blue(), 200));
        p.drawEllipse(QPointF(r.x, r.y), R, R);
        // Tactile ring: 20 segments of 18 degrees, lit on contact.
        for (int k = 0; k < core::kTactileSegments; ++k) {
            const bool lit = s.tactile & (1u << k);
            p.setPen(QPen(lit ? kTactile : QColor(255, 255, 255, 120), (lit ? 3.5 : 1.2) * px,
                          Qt::SolidLine, Qt::FlatCap));
            const QRectF box(r.x - R, r.y - R, 2 * R, 2 * R);
            const double startDeg = core::units::radToDeg(r.theta) + 18.0 * k + 1;
            // Qt's arc angles run counter-clockwise on screen; our y is flipped, so negate.
            p.drawArc(box, int(-startDeg * 16), int(-16 * 16));
        }
        // Heading.
        p.setPen(QPen(Qt::white, 2.5 * px, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(QPointF(r.x, r.y),
                   QPointF(r.x + 0.9 * R * std::cos(r.theta), r.y + 0.9 * R * std::sin(r.theta)));
    }
    p.restore();
    // Scale bar: 5 feet, bottom left, in screen space.
    const double feet = 5;
    const double len = feet * 12 * baseScale(size) * zoom_;
    const QPointF a(kMargin, size.height() - 10.0);
    p.setPen(QPen(QColor(40, 40, 40), 2));
    p.drawLine(a, a + QPointF(len, 0));
    p.drawLine(a, a + QPointF(0, -5));
    p.drawLine(a + QPointF(len, 0), a + QPointF(len, -5));
    QFont f = p.font();
    f.setPointSizeF(8.5);
    p.setFont(f);
    p.drawText(a + QPointF(len + 6, 0), QString("%1 ft").arg(feet));
}

void RoomView::paintEvent(QPaintEvent*) {
    QPainter p(this);
    paintRoom(p, size());
}

QImage RoomView::render(const QSize& size) {
    QImage img(size, QImage::Format_ARGB32_Premultiplied);
    QPainter p(&img);
    paintRoom(p, size);
    return img;
}

void RoomView::wheelEvent(QWheelEvent* e) {
    const double factor = std::pow(1.0015, e->angleDelta().y());
    const QPointF c(width() / 2.0, height() / 2.0);
    const QPointF at = e->position() - c - pan_;
    zoom_ = std::clamp(zoom_ * factor, 0.5, 12.0);
    pan_ = e->position() - c - at * factor;
    update();
}

void RoomView::mousePressEvent(QMouseEvent* e) {
    dragFrom_ = e->position() - pan_;
}

void RoomView::mouseMoveEvent(QMouseEvent* e) {
    if (e->buttons() & Qt::LeftButton) {
        pan_ = e->position() - dragFrom_;
        update();
    }
}

void RoomView::mouseDoubleClickEvent(QMouseEvent*) {
    resetView();
}

}  // namespace samuel::simview
