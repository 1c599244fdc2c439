#pragma once
/// Problems told to the person at the window, or, in a scripted run, to stderr. A scripted
/// run (`--exit-when-done`, `--screenshot`) never opens a modal dialog: nobody is there to
/// close it, so the problem is printed and the application exits with status 1.

#include <QString>

class QWidget;

namespace samuel::app {

/// Marks this process as scripted (from the command line, before the window exists).
void setScripted(bool on);
/// True in a scripted run.
bool isScripted();
/// A warning: a message box, or in a scripted run "samuel-studio: title: text" on stderr and
/// exit status 1 once the event loop runs.
void warn(QWidget* parent, const QString& title, const QString& text);
/// As warn(), for a failure (a critical message box).
void critical(QWidget* parent, const QString& title, const QString& text);

}  // namespace samuel::app
