// The worker pool: every job at once on threads of its own, errors passed on, loops inside
// loops, and parallel_for's items each done once.
#include <algorithm>
#include <atomic>
#include <catch2/catch.hpp>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <iterator>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/parallel.h"
#include "core/worker_pool.h"

using namespace strahl;

namespace {

/// Waits until `n` threads have arrived or a generous timeout passes; true if all arrived.
class Rendezvous {
public:
    explicit Rendezvous(int n) : left_(n) {}
    bool arrive() {
        std::unique_lock lock(mutex_);
        if (--left_ == 0) cv_.notify_all();
        return cv_.wait_for(lock, std::chrono::seconds(10), [&] { return left_ == 0; });
    }

private:
    std::mutex mutex_;
    std::condition_variable cv_;
    int left_;
};

}  // namespace

TEST_CASE("pool: every worker runs once, all at the same time", "[parallel]") {
    for (int workers : {1, 3, 8}) {
        INFO(workers << " workers");
        // Each job waits for all the others: this returns only if they run at once.
        Rendezvous all(workers);
        std::vector<int> runs(static_cast<size_t>(workers), 0);
        std::atomic<int> met{0};
        run_on_workers(workers, [&](int w) {
            ++runs[static_cast<size_t>(w)];
            if (all.arrive()) ++met;
        });
        CHECK(met == workers);
        CHECK(runs == std::vector<int>(static_cast<size_t>(workers), 1));
    }
}

TEST_CASE("pool: threads reserved ahead serve later runs, which make none", "[parallel]") {
    auto threads_now = [] {
        return std::distance(std::filesystem::directory_iterator("/proc/self/task"),
                             std::filesystem::directory_iterator());
    };
    reserve_workers(4);
    const auto before = threads_now();
    for (int run = 0; run < 3; ++run) {
        Rendezvous all(4);
        std::vector<std::thread::id> ids(4);
        run_on_workers(4, [&](int w) {
            ids[static_cast<size_t>(w)] = std::this_thread::get_id();
            all.arrive();
        });
        std::sort(ids.begin(), ids.end());
        CHECK(std::unique(ids.begin(), ids.end()) == ids.end());
        for (const auto& id : ids) CHECK(id != std::this_thread::get_id());
    }
    CHECK(threads_now() == before);
}

TEST_CASE("pool: a job's exception reaches the caller once all jobs are done", "[parallel]") {
    std::atomic<int> finished{0};
    CHECK_THROWS_WITH(run_on_workers(4,
                                     [&](int w) {
                                         if (w == 2) throw std::runtime_error("worker 2 failed");
                                         std::this_thread::sleep_for(std::chrono::milliseconds(20));
                                         ++finished;
                                     }),
                      "worker 2 failed");
    CHECK(finished == 3);
    // The pool goes on working after a failure.
    std::atomic<int> runs{0};
    run_on_workers(2, [&](int) { ++runs; });
    CHECK(runs == 2);
}

TEST_CASE("pool: a job may run a parallel loop of its own", "[parallel]") {
    std::atomic<int> inner{0};
    run_on_workers(2, [&](int) { parallel_for(5, 3, [&](std::size_t, int) { ++inner; }); });
    CHECK(inner == 10);
}

TEST_CASE("pool: the caller's tick runs while the jobs work", "[parallel]") {
    std::atomic<bool> release{false};
    int ticks = 0;
    run_on_workers(
        1,
        [&](int) {
            while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        },
        [&] {
            if (++ticks == 3) release = true;
        },
        std::chrono::milliseconds(5));
    CHECK(ticks == 3);
}

TEST_CASE("parallel_for: each item once, progress up to 1", "[parallel]") {
    std::vector<std::atomic<int>> done(1000);
    double last = 0.0;
    parallel_for(
        done.size(), 4, [&](std::size_t i, int) { ++done[i]; }, [&](double f) { last = f; });
    for (const auto& d : done) REQUIRE(d == 1);
    CHECK(last == 1.0);
}
