// Message boxes for a person, stderr and exit status 1 for a script.
#include "app/studio/common/notice.h"

#include <QCoreApplication>
#include <QMessageBox>
#include <QTimer>
#include <cstdio>

namespace samuel::app {

namespace {
bool scripted = false;

// True when told on stderr (a scripted run), which then ends with status 1.
bool toldOnStderr(const QString& title, const QString& text) {
    if (!scripted) return false;
    std::fprintf(stderr, "samuel-studio: %s: %s\n", qPrintable(title), qPrintable(text));
    // Queued: before the event loop runs, exit() would be lost.
    QTimer::singleShot(0, QCoreApplication::instance(), [] { QCoreApplication::exit(1); });
    return true;
}
}  // namespace

void setScripted(bool on) {
    scripted = on;
}

bool isScripted() {
    return scripted;
}

void warn(QWidget* parent, const QString& title, const QString& text) {
    if (!toldOnStderr(title, text)) QMessageBox::warning(parent, title, text);
}

void critical(QWidget* parent, const QString& title, const QString& text) {
    if (!toldOnStderr(title, text)) QMessageBox::critical(parent, title, text);
}

}  // namespace samuel::app
