// Chart export shared by the learning curve and the learner comparison.
#include "app/studio/common/chart_export.h"

#include <QCoreApplication>
#include <QEvent>
#include <QFileDialog>
#include <QPainter>
#include <QPixmap>
#include <QSvgGenerator>
#include <QWidget>

#include "app/studio/common/notice.h"

namespace samuel::app {

bool exportWidgetImage(QWidget* w, const QString& path, const QString& title, QSize size,
                       double scale) {
    // A visible widget gets its resize event at once, so it is laid out at the export size
    // for the render and then given its own size back.
    const QSize onScreen = w->size();
    if (size.isValid() && !size.isEmpty() && size != onScreen) {
        w->resize(size);
        // A chart lays itself out on a posted request: do it now, so the render has the
        // export's layout (its legend's full names at a wide size), not the screen's.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    }
    bool ok = false;
    if (path.endsWith(".svg", Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(w->size());
        svg.setViewBox(w->rect());
        svg.setTitle(title);
        QPainter p(&svg);
        w->render(&p);
        ok = p.end();
    } else {
        QPixmap pixmap(w->size() * scale);
        pixmap.setDevicePixelRatio(scale);
        pixmap.fill(Qt::white);
        QPainter p(&pixmap);
        p.setRenderHint(QPainter::Antialiasing);
        w->render(&p);
        p.end();
        ok = pixmap.save(path);
    }
    if (w->size() != onScreen) {
        w->resize(onScreen);
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    }
    return ok;
}

void askAndExport(QWidget* parent, const QString& title, const QString& suggested,
                  const std::function<bool(const QString&)>& image,
                  const std::function<bool(const QString&)>& csv) {
    const QString path = QFileDialog::getSaveFileName(parent, title, suggested,
                                                      "PNG (*.png);;SVG (*.svg);;CSV (*.csv)");
    if (path.isEmpty()) return;
    const bool ok = path.endsWith(".csv", Qt::CaseInsensitive) ? csv(path) : image(path);
    if (!ok) warn(parent, "Export failed", "Could not write " + path);
}

}  // namespace samuel::app
