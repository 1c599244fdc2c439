#pragma once
/// Ctrl-C and SIGTERM for the commands that run long (learn, polish, sweep): the first raises
/// a flag the work polls between episodes, so what is done is saved; a second kills at once.
#include <atomic>

namespace samuel::app::cli {

/// Lowers the flag, catches SIGINT and SIGTERM, and returns the flag they raise.
std::atomic<bool>& catchInterrupts();
/// Puts the signals back to their defaults (the flag keeps its value).
void releaseInterrupts();

}  // namespace samuel::app::cli
