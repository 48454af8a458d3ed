#include "core/thread_pool.hpp"

#include <exception>

namespace tessera {

ThreadPool::ThreadPool(unsigned threads) : slices_(threads) {
    workers_.reserve(threads);
    for (unsigned i = 0; i < threads; ++i) workers_.emplace_back([this, i] { worker_loop(i); });
}

ThreadPool::~ThreadPool() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    for (auto& w : workers_) w.join();
}

void ThreadPool::parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn) {
    if (count == 0) return;
    if (workers_.empty() || count == 1) {  // one item: waking a worker only adds its latency
        for (std::size_t i = 0; i < count; ++i) fn(i);
        return;
    }
    std::unique_lock lock(mutex_);
    job_ = &fn;
    const std::size_t n = slices_.size();
    for (std::size_t k = 0; k < n; ++k) {
        slices_[k].next.store(count * k / n, std::memory_order_relaxed);
        slices_[k].end = count * (k + 1) / n;
    }
    busy_ = thread_count();
    error_ = nullptr;
    ++generation_;
    wake_.notify_all();
    done_.wait(lock, [this] { return busy_ == 0; });
    job_ = nullptr;
    if (error_) std::rethrow_exception(error_);
}

void ThreadPool::run_items(Slice& slice, const std::function<void(std::size_t)>& job) {
    for (;;) {
        const std::size_t i = slice.next.fetch_add(1, std::memory_order_relaxed);
        if (i >= slice.end) return;
        try {
            job(i);
        } catch (...) {
            std::lock_guard lock(mutex_);
            if (!error_) error_ = std::current_exception();
            for (Slice& s : slices_) s.next.store(s.end, std::memory_order_relaxed);  // stop handing out work
        }
    }
}

void ThreadPool::worker_loop(unsigned index) {
    std::uint64_t seen = 0;
    for (;;) {
        const std::function<void(std::size_t)>* job = nullptr;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            job = job_;
        }
        // Its own slice first, then whatever is left of the others'.
        const std::size_t n = slices_.size();
        for (std::size_t k = 0; k < n; ++k) run_items(slices_[(index + k) % n], *job);
        std::lock_guard lock(mutex_);
        if (--busy_ == 0) done_.notify_one();
    }
}

}  // namespace tessera
