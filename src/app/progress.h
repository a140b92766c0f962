// A progress bar on stderr, drawn only when stderr is a terminal.
#pragma once

#include <chrono>
#include <string>

namespace strahl {

class ProgressBar {
public:
    /// `enabled` false (quiet, or stderr not a terminal) makes every call a no-op.
    ProgressBar(std::string label, bool enabled);
    ~ProgressBar();

    /// Redraws with `fraction` (0..1) done and an estimate of the time left.
    void update(double fraction);
    /// Clears the bar's line.
    void finish();

    /// Whether stderr is a terminal (a bar would be seen).
    static bool stderr_is_terminal();

private:
    std::string label_;
    bool enabled_;
    bool drawn_ = false;
    std::chrono::steady_clock::time_point start_;
};

/// "1.2 s", "3 min 04 s", "1 h 02 min".
std::string format_duration(double seconds);

}  // namespace strahl
