#pragma once
/// Writing a chart (or any widget) as PNG or SVG, one way for every chart of the studio.

#include <QSize>
#include <QString>
#include <functional>

class QWidget;

namespace samuel::app {

/// Renders w to path: SVG when the name ends in .svg, else a bitmap; false on failure.
/// `size` (logical pixels; empty: as on screen) lays the widget out at that size for the
/// export; `scale` multiplies the bitmap's pixels (2: twice the resolution, same layout).
bool exportWidgetImage(QWidget* w, const QString& path, const QString& title, QSize size = {},
                       double scale = 1.0);

/// A window's Export…: asks for a file (PNG, SVG or CSV), writes it with csv() when the name
/// ends in .csv and with image() otherwise, and says so in a message box when that failed.
void askAndExport(QWidget* parent, const QString& title, const QString& suggested,
                  const std::function<bool(const QString&)>& image,
                  const std::function<bool(const QString&)>& csv);

}  // namespace samuel::app
