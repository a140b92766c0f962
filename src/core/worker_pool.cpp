// The worker pool: idle threads wait for tasks on one queue; a run waits for its own tasks.
#include "core/worker_pool.h"

#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace strahl {

namespace {

/// One run_on_workers call: its tasks count down here.
struct Run {
    const std::function<void(int)>* job = nullptr;
    int left = 0;
    std::exception_ptr failure;
    std::condition_variable done;
};

struct Task {
    Run* run;
    int worker;
};

class Pool {
public:
    ~Pool() {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    void reserve(int workers) {
        std::lock_guard lock(mutex_);
        grow_to(workers);
    }

    void run(int workers, const std::function<void(int)>& job, const std::function<void()>& on_tick,
             std::chrono::milliseconds tick) {
        Run r;
        r.job = &job;
        r.left = workers;
        std::unique_lock lock(mutex_);
        // Every task gets a thread at once, so a job may itself run a parallel loop.
        grow_to(static_cast<int>(tasks_.size()) + workers + busy_);
        for (int w = 0; w < workers; ++w) tasks_.push_back({&r, w});
        wake_.notify_all();
        while (!r.done.wait_for(lock, tick, [&] { return r.left == 0; }))
            if (on_tick) {
                lock.unlock();
                on_tick();
                lock.lock();
            }
        if (r.failure) std::rethrow_exception(r.failure);
    }

private:
    std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Task> tasks_;
    std::vector<std::thread> threads_;
    int busy_ = 0;
    bool stopping_ = false;

    void grow_to(int count) {
        while (static_cast<int>(threads_.size()) < count)
            threads_.emplace_back([this] { serve(); });
    }

    void serve() {
        std::unique_lock lock(mutex_);
        while (true) {
            wake_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
            if (tasks_.empty()) return;  // stopping
            Task t = tasks_.front();
            tasks_.pop_front();
            ++busy_;
            lock.unlock();
            std::exception_ptr failure;
            try {
                (*t.run->job)(t.worker);
            } catch (...) {
                failure = std::current_exception();
            }
            lock.lock();
            --busy_;
            if (failure && !t.run->failure) t.run->failure = failure;
            if (--t.run->left == 0) t.run->done.notify_all();
        }
    }
};

Pool& pool() {
    static Pool instance;
    return instance;
}

}  // namespace

void reserve_workers(int workers) {
    pool().reserve(workers);
}

void run_on_workers(int workers, const std::function<void(int)>& job,
                    const std::function<void()>& on_tick, std::chrono::milliseconds tick) {
    if (workers <= 0) return;
    pool().run(workers, job, on_tick, tick);
}

}  // namespace strahl
