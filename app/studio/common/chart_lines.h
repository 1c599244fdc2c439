#pragma once
/// The learning-curve chart's drawing pieces: a styled line series and a reference line's
/// label.

#include <QColor>
#include <QString>

class QChart;
class QGraphicsSimpleTextItem;
class QLineSeries;

namespace samuel::app {

/// A line series named `name`, drawn in c at `width` px with `style`.
QLineSeries* chartLine(const QString& name, const QColor& c, qreal width,
                       Qt::PenStyle style = Qt::SolidLine);
/// A reference line's name on a pale plate in the line's colour, a child of chart, hidden
/// until LearningCurveChart places it; `tip` on hover.
QGraphicsSimpleTextItem* referenceLabel(QChart* chart, QLineSeries* s, const QString& text,
                                        const QString& tip);

}  // namespace samuel::app
