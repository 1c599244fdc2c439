/// Chart export shared by the learning curve and the learner comparison.
#include "app/studio/chart_export.h"

#include <QPainter>
#include <QPixmap>
#include <QSvgGenerator>
#include <QWidget>

namespace samuel::app {

bool exportWidgetImage(QWidget* w, const QString& path, const QString& title) {
    if (path.endsWith(".svg", Qt::CaseInsensitive)) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(w->size());
        svg.setViewBox(w->rect());
        svg.setTitle(title);
        QPainter p(&svg);
        w->render(&p);
        return p.end();
    }
    return w->grab().save(path);
}

}  // namespace samuel::app
