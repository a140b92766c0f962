// parallel_for: items handed out one at a time to the workers of core/worker_pool.
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <thread>

#include "core/worker_pool.h"

namespace strahl {

int worker_count(int requested) {
    if (requested > 0) return requested;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t, int)>& work,
                  const std::function<void(double)>& on_progress) {
    if (count == 0) return;
    const int workers = static_cast<int>(
        std::min<std::size_t>(static_cast<std::size_t>(worker_count(threads)), count));
    if (workers == 1 && !on_progress) {
        // Nobody to report to: the calling thread does the work, with no hand-over to a
        // worker (volume mode runs thousands of small loops, one per group of solids).
        for (std::size_t i = 0; i < count; ++i) work(i, 0);
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::atomic<bool> failed{false};
    // A worker that throws stops the others at their next item; run_on_workers rethrows.
    auto worker = [&](int id) {
        try {
            for (std::size_t i = next++; i < count && !failed.load(std::memory_order_relaxed);
                 i = next++) {
                work(i, id);
                ++done;
            }
        } catch (...) {
            failed = true;
            throw;
        }
    };
    run_on_workers(workers, worker, [&] {
        if (on_progress) on_progress(static_cast<double>(done.load()) / static_cast<double>(count));
    });
    if (on_progress) on_progress(1.0);
}

}  // namespace strahl
