// The signal handlers behind InterruptGuard.
#include "app/interrupt.h"

#include <csignal>

namespace strahl {

namespace {

std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int) {
    // A second Ctrl-C ends the process at once, as users expect when a stop takes too long.
    if (g_interrupted.exchange(true)) std::_Exit(kInterruptedExit);
}

}  // namespace

InterruptGuard::InterruptGuard() {
    g_interrupted = false;
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

const std::atomic<bool>& interrupted() {
    return g_interrupted;
}

}  // namespace strahl
