#pragma once
/// The top-down room view: walls, boxes, start, goal and its radius, a scale bar in feet,
/// the robot disc with its heading, sonar and IR readings, lit tactile segments and the path.
/// Zoom with the wheel, pan by dragging; double-click resets the view.

#include <QWidget>

#include "simview/room_snapshot.h"

namespace samuel::simview {

/// Paints RoomSnapshot values. GUI thread only.
class RoomView : public QWidget {
    Q_OBJECT
public:
    explicit RoomView(QWidget* parent = nullptr);

    /// Shows a new frame.
    void setSnapshot(const RoomSnapshot& snapshot);
    const RoomSnapshot& snapshot() const { return snapshot_; }

    /// Layers that can be switched on and off.
    void setShowSonar(bool on);
    void setShowIr(bool on);
    void setShowPath(bool on);
    void setShowRegions(bool on);
    bool showSonar() const { return showSonar_; }
    bool showIr() const { return showIr_; }

    /// Resets zoom and pan so the whole room fits.
    void resetView();

    /// Renders the current frame into an image of the given size (for tests and export).
    QImage render(const QSize& size);

    /// Widget coordinates of a room point (inches), under the current zoom and pan.
    QPointF toWidget(double x, double y) const;

    QSize sizeHint() const override { return {720, 580}; }

protected:
    void paintEvent(QPaintEvent*) override;
    void wheelEvent(QWheelEvent*) override;
    void mousePressEvent(QMouseEvent*) override;
    void mouseMoveEvent(QMouseEvent*) override;
    void mouseDoubleClickEvent(QMouseEvent*) override;

private:
    void paintRoom(QPainter& p, const QSize& size) const;
    double baseScale(const QSize& size) const;
    QTransform transform(const QSize& size) const;

    RoomSnapshot snapshot_;
    bool showSonar_ = true;
    bool showIr_ = true;
    bool showPath_ = true;
    bool showRegions_ = false;
    double zoom_ = 1.0;
    QPointF pan_;
    QPointF dragFrom_;
};

}  // namespace samuel::simview
