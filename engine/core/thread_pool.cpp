#include "core/thread_pool.hpp"

#include <algorithm>
#include <utility>

#if defined(__linux__)
#include <sched.h>
#endif

namespace tessera {
namespace {

// The cores this process may run on: its affinity mask's, where the system has one (taskset,
// a container's CPU set), which std::thread::hardware_concurrency does not read.
unsigned usable_cores() {
#if defined(__linux__)
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(std::max(1, CPU_COUNT(&set)));
#endif
    return std::max(1u, std::thread::hardware_concurrency());
}

inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#else
    std::this_thread::yield();
#endif
}

// Calls done() until it is true or `budget` has passed; returns whether it became true. (The
// clock is read every 64 pauses: a read costs more than a pause.)
template <class Done>
bool spin_until(std::chrono::microseconds budget, const Done& done) {
    if (budget.count() == 0) return done();
    const auto deadline = std::chrono::steady_clock::now() + budget;
    for (unsigned spins = 1;; ++spins) {
        if (done()) return true;
        spin_pause();
        if (spins % 64 == 0 && std::chrono::steady_clock::now() > deadline) return done();
    }
}

}  // namespace

ThreadPool::ThreadPool(unsigned threads) : threads_(threads), slices_(std::max(1u, threads)) {
    // More threads than cores: a spinning thread would take a core from one with work (pinned
    // to one CPU, a job of 2 threads that spun took 1.6x the time of one that slept).
    if (threads > usable_cores()) spin_ = std::chrono::microseconds(0);
    const unsigned workers = threads > 1 ? threads - 1 : 0;
    workers_.reserve(workers);
    for (unsigned i = 0; i < workers; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_.store(true, std::memory_order_relaxed);
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
}

void ThreadPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn) {
    parallel_for(count, Job([&fn](std::size_t i, unsigned) { fn(i); }));
}

void ThreadPool::parallel_for(std::size_t count, const Job& fn) {
    if (count == 0) return;
    if (workers_.empty() || count == 1) {  // one item: waking a worker only adds its latency
        for (std::size_t i = 0; i < count; ++i) fn(i, 0);
        return;
    }
    // (Every worker is done with the job before: wait_for_workers saw busy_ reach 0.)
    const std::size_t n = slices_.size();
    for (std::size_t k = 0; k < n; ++k) {
        slices_[k].next.store(count * k / n, std::memory_order_relaxed);
        slices_[k].end = count * (k + 1) / n;
    }
    job_ = &fn;  // (error_ is empty: the job before took its exception, if any)
    busy_.store(static_cast<unsigned>(workers_.size()), std::memory_order_relaxed);
    {
        // (Under the mutex: a worker about to sleep tests the generation under it.)
        std::lock_guard lock(mutex_);
        generation_.fetch_add(1, std::memory_order_release);  // publishes the slices and the job
    }
    wake_.notify_all();  // (no system call when no worker sleeps)
    run_slices(0, fn);
    wait_for_workers();
    job_ = nullptr;
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void ThreadPool::run_slices(unsigned self, const Job& job) {
    const std::size_t n = slices_.size();
    for (std::size_t k = 0; k < n; ++k) run_items(slices_[(self + k) % n], self, job);
}

void ThreadPool::run_items(Slice& slice, unsigned self, const Job& job) {
    for (;;) {
        const std::size_t i = slice.next.fetch_add(1, std::memory_order_relaxed);
        if (i >= slice.end) return;
        try {
            job(i, self);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            for (Slice& s : slices_) s.next.store(s.end, std::memory_order_relaxed);  // stop handing out work
        }
    }
}

void ThreadPool::wait_for_workers() {
    const auto done = [this] { return busy_.load(std::memory_order_acquire) == 0; };
    if (spin_until(spin_, done)) return;
    std::unique_lock lock(mutex_);
    done_.wait(lock, done);
}

const ThreadPool::Job* ThreadPool::wait_for_job(std::uint64_t seen) {
    const auto ready = [&] {
        return generation_.load(std::memory_order_acquire) != seen || stop_.load(std::memory_order_relaxed);
    };
    if (!spin_until(spin_, ready)) {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, ready);
    }
    // (A pool is not destroyed while it runs a job: stop_ means no job is coming.)
    return stop_.load(std::memory_order_relaxed) ? nullptr : job_;
}

void ThreadPool::worker_loop(unsigned index) {
    // The caller waits for every worker to finish each job before it publishes the next, so
    // the generations come one at a time.
    for (std::uint64_t seen = 0;; ++seen) {
        const Job* job = wait_for_job(seen);
        if (!job) return;
        run_slices(index + 1, *job);
        if (busy_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            std::lock_guard lock(mutex_);  // (the caller tests busy_ under it before it sleeps)
            done_.notify_one();
        }
    }
}

}  // namespace tessera
