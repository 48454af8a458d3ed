#pragma once
// A fixed set of worker threads that runs parallel_for jobs. Work items are claimed from an
// atomic counter, so which thread runs an item varies from run to run; every caller must
// therefore make each item's result independent of the thread and of the order (the
// rasterizer does so by giving each tile to exactly one item). With 0 threads everything
// runs on the calling thread, in index order, which is what a debugger session wants.
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace tessera {

class ThreadPool {
public:
    explicit ThreadPool(unsigned threads);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned thread_count() const { return static_cast<unsigned>(workers_.size()); }

    // Calls fn(i) for i in [0, count) and returns when all calls have returned.
    // Exceptions thrown by fn are rethrown here (the first one).
    void parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn);

private:
    void worker_loop();

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(std::size_t)>* job_ = nullptr;
    std::size_t job_count_ = 0;
    std::atomic<std::size_t> next_{0};
    unsigned busy_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

}  // namespace tessera
