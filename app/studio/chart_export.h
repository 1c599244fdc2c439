#pragma once
/// Writing a chart (or any widget) as PNG or SVG, one way for every chart of the studio.

#include <QString>

class QWidget;

namespace samuel::app {

/// Renders w to path: SVG when the name ends in .svg, else a bitmap; false on failure.
bool exportWidgetImage(QWidget* w, const QString& path, const QString& title);

}  // namespace samuel::app
