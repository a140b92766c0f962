// Ctrl-C during long work: the first SIGINT (or SIGTERM) only raises a flag the render loop
// polls between tiles, so the command can stop within a second, write nothing half-done (or
// what is done, if asked) and exit with the shell's code for an interrupt, 130.
#pragma once

#include <atomic>

namespace strahl {

/// Installs the handlers; while the returned guard lives, a signal sets interrupted().
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// The flag the signal handlers raise.
const std::atomic<bool>& interrupted();

/// The exit code after an interrupt (128 + SIGINT).
inline constexpr int kInterruptedExit = 130;

}  // namespace strahl
