// The worker pool behind parallel_for.
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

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
    std::atomic<std::size_t> next{0};
    std::atomic<std::size_t> done{0};
    std::atomic<bool> failed{false};
    std::exception_ptr failure;
    std::mutex mutex;
    std::condition_variable finished_cv;
    int finished = 0;

    auto worker = [&](int id) {
        try {
            for (std::size_t i = next++; i < count && !failed.load(std::memory_order_relaxed);
                 i = next++) {
                work(i, id);
                ++done;
            }
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!failure) failure = std::current_exception();
            failed = true;
        }
        std::lock_guard lock(mutex);
        ++finished;
        finished_cv.notify_one();
    };

    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers));
    for (int i = 0; i < workers; ++i) pool.emplace_back(worker, i);
    {
        std::unique_lock lock(mutex);
        while (!finished_cv.wait_for(lock, std::chrono::milliseconds(100),
                                     [&] { return finished == workers; })) {
            if (on_progress)
                on_progress(static_cast<double>(done.load()) / static_cast<double>(count));
        }
    }
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    if (on_progress) on_progress(1.0);
}

}  // namespace strahl
