// Stopping long work from outside (Ctrl-C): a flag the work polls between items, and the
// exception that unwinds it. Thrown inside parallel_for, it stops the other workers and is
// rethrown on the calling thread once all have stopped.
#pragma once

#include <atomic>
#include <exception>

namespace strahl {

/// The work was stopped because its cancel flag was raised; nothing it made is complete.
struct Cancelled : std::exception {
    const char* what() const noexcept override { return "cancelled"; }
};

/// Throws Cancelled if `flag` is set (a null flag never is).
inline void throw_if_cancelled(const std::atomic<bool>* flag) {
    if (flag && flag->load(std::memory_order_relaxed)) throw Cancelled{};
}

}  // namespace strahl
