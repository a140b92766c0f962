// The process's worker threads, made once and reused by every parallel loop. Made ahead of
// time, they let other work start before them that would block making a thread: while the
// dynamic loader maps a library, pthread_create waits for it (io/image_module.h).
#pragma once

#include <chrono>
#include <functional>

namespace strahl {

/// Makes sure at least `workers` pool threads exist, so later run_on_workers calls of that
/// size create none.
void reserve_workers(int workers);

/// Runs job(0) .. job(workers - 1) at once, each on a pool thread of its own (made if none is
/// idle), and returns when all have returned. Meanwhile `on_tick`, if set, runs on the calling
/// thread every `tick`. Jobs should not throw; if one does, the first exception is rethrown
/// once all have returned.
void run_on_workers(int workers, const std::function<void(int worker)>& job,
                    const std::function<void()>& on_tick = {},
                    std::chrono::milliseconds tick = std::chrono::milliseconds(100));

}  // namespace strahl
