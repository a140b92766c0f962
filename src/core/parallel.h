// Work items spread over worker threads, with progress reported from the calling thread and a
// worker's exception rethrown after all have stopped. The items' results go to slots the
// caller owns, so any reduction can be done in item order: the same answer for any thread
// count.
#pragma once

#include <cstddef>
#include <functional>

namespace strahl {

/// The number of workers for `requested` (0: one per hardware thread).
int worker_count(int requested);

/// Runs `work(item, worker)` for every item in [0, count) on `threads` workers (0: all
/// cores); worker ids are 0 .. workers-1, for per-worker scratch space. `on_progress`, if set,
/// gets the fraction of items done about ten times a second, on the calling thread. With one
/// worker and no `on_progress` the items run on the calling thread itself.
void parallel_for(std::size_t count, int threads,
                  const std::function<void(std::size_t item, int worker)>& work,
                  const std::function<void(double)>& on_progress = {});

}  // namespace strahl
