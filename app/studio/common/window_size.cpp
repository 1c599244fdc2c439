// Window sizes bounded by the screen.
#include "app/studio/common/window_size.h"

#include <QGuiApplication>
#include <QScreen>
#include <QWidget>

namespace samuel::app {

void fitToScreen(QWidget* w, QSize preferred, QSize available) {
    if (available.isEmpty()) {
        const QScreen* s = w->screen() ? w->screen() : QGuiApplication::primaryScreen();
        if (!s) return w->resize(preferred);
        available = s->availableGeometry().size();
    }
    const QSize room(available.width(), available.height() - kFrameAllowance);
    w->resize(preferred.boundedTo(room).expandedTo(w->minimumSizeHint().boundedTo(room)));
}

}  // namespace samuel::app
