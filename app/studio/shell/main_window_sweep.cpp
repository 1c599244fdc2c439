// The main window's way to a sweep: File -> Open sweep... and --sweep DIR.
#include <QFileDialog>

#include "app/studio/common/notice.h"
#include "app/studio/measure/sweep_window.h"
#include "app/studio/shell/main_window.h"

namespace samuel::app {

SweepWindow* MainWindow::openSweep(const QString& dir, QString* error) {
    QString path = dir;
    if (path.isEmpty())
        path =
            QFileDialog::getExistingDirectory(this, "Open a sweep directory (samuel sweep --out)");
    if (path.isEmpty()) return nullptr;
    if (!sweep_) {
        sweep_ = new SweepWindow(this);
        sweep_->setAttribute(Qt::WA_DeleteOnClose, false);
    }
    QString why;
    if (!sweep_->openSweep(path, &why)) {
        if (error)
            *error = why;
        else
            warn(this, "Cannot open the sweep", why);
        return nullptr;
    }
    sweep_->show();
    sweep_->raise();
    return sweep_;
}

}  // namespace samuel::app
