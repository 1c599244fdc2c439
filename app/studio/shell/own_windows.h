#pragma once
/// The command line's windows of their own (--compare, --sweep, --transfer), for main().
#include <optional>

#include "app/studio/shell/studio_command.h"

namespace samuel::app {

class MainWindow;

/// Opens what the command line asks for beside w. With --screenshot, saves that window and
/// ends the application (its exit code returned once it has run); an exit code too when an
/// option is wrong; nullopt when main() goes on.
std::optional<int> openOwnWindows(MainWindow& w, const StudioCommand& c);

}  // namespace samuel::app
