// Drawing the progress bar.
#include "app/progress.h"

#include <fmt/core.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace strahl {

namespace {
constexpr int kBarWidth = 30;
}

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
    finish();
}

bool ProgressBar::stderr_is_terminal() {
    return isatty(STDERR_FILENO) == 1;
}

void ProgressBar::update(double fraction) {
    if (!enabled_) return;
    fraction = std::min(1.0, std::max(0.0, fraction));
    double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::string left = "--";
    if (fraction > 0.01) left = format_duration(elapsed * (1.0 - fraction) / fraction);
    int filled = static_cast<int>(std::lround(fraction * kBarWidth));
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(kBarWidth, '.');
    fmt::print(stderr, "\r{} [{}] {:3.0f}%  {} left \x1b[K", label_, bar, 100.0 * fraction, left);
    std::fflush(stderr);
    drawn_ = true;
}

void ProgressBar::finish() {
    if (!drawn_) return;
    fmt::print(stderr, "\r\x1b[K");
    std::fflush(stderr);
    drawn_ = false;
}

std::string format_duration(double seconds) {
    if (seconds < 60.0) return fmt::format("{:.1f} s", seconds);
    auto s = static_cast<long long>(std::lround(seconds));
    if (s < 3600) return fmt::format("{} min {:02d} s", s / 60, s % 60);
    return fmt::format("{} h {:02d} min", s / 3600, (s % 3600) / 60);
}

}  // namespace strahl
