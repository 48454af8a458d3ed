#pragma once
// A fixed set of threads that runs parallel_for jobs: the calling thread and threads - 1
// workers. Each thread owns a contiguous slice of the items and claims them in order from its
// slice's atomic cursor; a thread whose slice is done then helps finish the others', item by
// item. Contiguous slices matter for the passes that write large images: two cores writing
// interleaved rows or tiles of the same buffers ran no faster than one on the 2-core machine
// (docs/performance.md, "Thread scaling"), while halves scaled 2x. Which thread runs an item
// still varies from run to run, so every caller must make each item's result independent of
// the thread and of the order (the rasterizer does so by giving each tile to exactly one item).
// With 0 or 1 threads everything runs on the calling thread, in index order, which is what a
// debugger session wants; so does a job of one item, which a worker would only start later.
//
// Why the caller works, and why the workers spin a while before they sleep: a job handed to
// sleeping threads and waited for asleep took 33-36 us on this machine's 2 vCPUs, however
// little it did (two wake-ups of a halted vCPU), and a 1 M-triangle frame's G-buffer runs six
// jobs (docs/performance.md, step 47). A worker that has just finished a job sees the next one
// within a spin; after kSpin without one it sleeps, so an idle pool costs no CPU.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <exception>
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

    // The threads a job runs on, the caller's included, as asked for (0: the caller alone).
    unsigned thread_count() const { return threads_; }

    // A job told which thread runs each item: fn(item, thread).
    using Job = std::function<void(std::size_t, unsigned)>;

    // Calls fn(i) for i in [0, count) and returns when all calls have returned.
    // Exceptions thrown by fn are rethrown here (the first one).
    void parallel_for(std::size_t count, const std::function<void(std::size_t)>& fn);
    // The same, telling fn(i, thread) which thread runs item i: 0 the caller, below
    // max(1, thread_count()). One thread runs its items one at a time, so a job may keep state
    // per thread. Thread k's own slice is the k-th of count items cut in thread_count()
    // contiguous slices, the same for every job of that count: jobs whose items read what the
    // same items of an earlier job wrote find it in their own core's cache (the front end's
    // phases: docs/performance.md, step 49).
    void parallel_for(std::size_t count, const Job& fn);

    // How long a worker waits for the next job awake before it sleeps.
    static constexpr std::chrono::microseconds kSpin{200};

private:
    // One thread's share of the current job: items [next, end), claimed by fetch_add.
    struct alignas(64) Slice {
        std::atomic<std::size_t> next{0};
        std::size_t end = 0;
    };

    void worker_loop(unsigned index);
    // The job of the generation after `seen`, once it is published, or null at stop.
    const Job* wait_for_job(std::uint64_t seen);
    // The caller's wait for every worker to finish the current job.
    void wait_for_workers();
    // Runs the job's items on thread `self`: its own slice first, then what is left of the others'.
    void run_slices(unsigned self, const Job& job);
    void run_items(Slice& slice, unsigned self, const Job& job);

    unsigned threads_;
    std::chrono::microseconds spin_ = kSpin;  // (none where the threads outnumber the cores)
    std::vector<std::thread> workers_;
    std::vector<Slice> slices_;  // [0] the caller's, [k + 1] worker k's
    const Job* job_ = nullptr;
    std::atomic<std::uint64_t> generation_{0};  // published jobs; a worker takes each one once
    std::atomic<unsigned> busy_{0};             // workers not yet done with the current job
    std::atomic<bool> stop_{false};
    // Sleeping: a worker waits on wake_ for the next generation, the caller on done_ for busy_ == 0.
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    std::exception_ptr error_;  // (under mutex_)
};

}  // namespace tessera
