// The one Ctrl-C flag of the command line.
#include "app/cli/interrupt.h"

#include <csignal>

namespace samuel::app::cli {

namespace {
std::atomic<bool> interrupted{false};
extern "C" void onInterrupt(int sig) {
    interrupted = true;
    std::signal(sig, SIG_DFL);  // a second one kills
}
}  // namespace

std::atomic<bool>& catchInterrupts() {
    interrupted = false;
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
    return interrupted;
}

void releaseInterrupts() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

}  // namespace samuel::app::cli
