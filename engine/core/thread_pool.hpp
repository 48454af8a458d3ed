#pragma once
// A fixed set of worker threads that runs parallel_for jobs. Each worker owns a contiguous
// slice of the items and claims them in order from its slice's atomic cursor; a worker whose
// slice is done then helps finish the others', item by item. Contiguous slices matter for
// the passes that write large images: two cores writing interleaved rows or tiles of the
// same buffers ran no faster than one on the 2-core machine (docs/performance.md, "Thread
// scaling"), while halves scaled 2x. Which thread runs an item still varies from run to run,
// so every caller must make each item's result independent of the thread and of the order
// (the rasterizer does so by giving each tile to exactly one item). With 0 threads everything
// runs on the calling thread, in index order, which is what a debugger session wants; so does
// a job of one item, which a worker would only start later.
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
    // One worker's share of the current job: items [next, end), claimed by fetch_add.
    struct alignas(64) Slice {
        std::atomic<std::size_t> next{0};
        std::size_t end = 0;
    };

    void worker_loop(unsigned index);
    void run_items(Slice& slice, const std::function<void(std::size_t)>& job);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const std::function<void(std::size_t)>* job_ = nullptr;
    std::vector<Slice> slices_;
    unsigned busy_ = 0;
    std::uint64_t generation_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

}  // namespace tessera
