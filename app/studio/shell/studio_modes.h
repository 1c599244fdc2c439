#pragma once
/// samuel-studio's modes, one function each, carried out on the window the command opened.
/// Each returns the exit code when the mode ends the application by itself (a screenshot, an
/// error), nullopt when main() goes on to the next.

#include <optional>

#include "app/studio/shell/studio_command.h"

namespace samuel::app {

class MainWindow;

/// Threads, the flags that win over remembered toggles, the experiment: before the window shows.
std::optional<int> prepareWindow(MainWindow& w, const StudioCommand& c);
/// --guide (with --screenshot: its picture, then exit).
std::optional<int> openGuide(MainWindow& w, const StudioCommand& c);
/// --edit FILE (--drive N, --tab text|table, --screenshot).
std::optional<int> openEditor(MainWindow& w, const StudioCommand& c);
/// --tab, --compare, --sweep, --transfer, --policy, --watch.
std::optional<int> arrangeWindow(MainWindow& w, const StudioCommand& c);
/// --run, --open, --screenshot of the main window, --exit-when-done.
std::optional<int> runOrOpen(MainWindow& w, const StudioCommand& c);

}  // namespace samuel::app
