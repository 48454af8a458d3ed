// The thread pool's contract (engine/core/thread_pool.hpp): every item runs once, the caller
// is one of the threads, a job told each item's thread runs each thread's own slice first,
// 0 or 1 threads run in index order on the caller, an exception comes back to the caller and
// leaves the pool usable, and jobs that follow one another at once (what the workers' spin is
// for) or after the workers have gone to sleep all complete.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/thread_pool.hpp"

namespace tessera {
namespace {

TEST(ThreadPool, EveryItemRunsOnceForAnyCountAndThreads) {
    for (unsigned threads : {0u, 1u, 2u, 3u, 5u}) {
        ThreadPool pool(threads);
        EXPECT_EQ(pool.thread_count(), threads);
        for (std::size_t count : {0u, 1u, 2u, 3u, 7u, 64u, 1000u}) {
            std::vector<std::atomic<int>> runs(count);
            pool.parallel_for(count, [&](std::size_t i) { runs[i].fetch_add(1, std::memory_order_relaxed); });
            for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1) << threads << " threads, item " << i << " of " << count;
        }
    }
}

TEST(ThreadPool, ZeroOrOneThreadRunsInOrderOnTheCaller) {
    for (unsigned threads : {0u, 1u}) {
        ThreadPool pool(threads);
        std::vector<std::size_t> order;
        bool on_caller = true;
        const std::thread::id caller = std::this_thread::get_id();
        pool.parallel_for(50, [&](std::size_t i) {
            order.push_back(i);
            on_caller = on_caller && std::this_thread::get_id() == caller;
        });
        ASSERT_EQ(order.size(), 50u);
        for (std::size_t i = 0; i < order.size(); ++i) EXPECT_EQ(order[i], i);
        EXPECT_TRUE(on_caller) << threads << " threads";
    }
}

// N threads are the caller and N - 1 workers: a job's items run on at most N threads, and
// the caller is one of them. (It runs its own slice first, but a worker that finished its own
// may take from it first: over 20 jobs of slow items the caller runs some.)
TEST(ThreadPool, TheCallerIsOneOfTheThreads) {
    ThreadPool pool(3);
    std::set<std::thread::id> seen;
    std::mutex m;
    bool caller_ran = false;
    const std::thread::id caller = std::this_thread::get_id();
    for (int job = 0; job < 20; ++job)
        pool.parallel_for(30, [&](std::size_t) {
            std::this_thread::sleep_for(std::chrono::microseconds(50));
            std::lock_guard lock(m);
            seen.insert(std::this_thread::get_id());
            caller_ran = caller_ran || std::this_thread::get_id() == caller;
        });
    EXPECT_LE(seen.size(), 3u);
    EXPECT_TRUE(caller_ran);
}

// The thread number a job is told: below max(1, threads), one per OS thread, 0 the caller's;
// one thread runs its items one at a time (the plain per-thread counters below are raced by
// nothing, which TSan checks); and a thread that is not held up takes its own slice, in order.
TEST(ThreadPool, EachItemIsToldItsThreadWhichRunsItsOwnSliceFirst) {
    for (unsigned threads : {0u, 1u, 2u, 3u, 5u}) {
        ThreadPool pool(threads);
        const unsigned n = std::max(1u, threads);
        for (std::size_t count : {1u, 2u, 7u, 1000u}) {
            std::vector<long> per_thread(n, 0);
            std::vector<std::thread::id> id(n);
            std::vector<std::atomic<int>> runs(count);
            std::atomic<bool> in_range{true}, same_os_thread{true};
            const std::thread::id caller = std::this_thread::get_id();
            std::mutex m;
            pool.parallel_for(count, [&](std::size_t i, unsigned thread) {
                if (thread >= n) {
                    in_range = false;
                    return;
                }
                {
                    std::lock_guard lock(m);
                    if (id[thread] == std::thread::id()) id[thread] = std::this_thread::get_id();
                    if (id[thread] != std::this_thread::get_id()) same_os_thread = false;
                }
                ++per_thread[thread];
                runs[i].fetch_add(1, std::memory_order_relaxed);
            });
            ASSERT_TRUE(in_range) << threads << " threads";
            EXPECT_TRUE(same_os_thread) << threads << " threads";
            if (id[0] != std::thread::id()) {
                EXPECT_EQ(id[0], caller) << "thread 0 is the caller";
            }
            long total = 0;
            for (long c : per_thread) total += c;
            EXPECT_EQ(total, static_cast<long>(count));
            for (std::size_t i = 0; i < count; ++i) ASSERT_EQ(runs[i].load(), 1);
        }
    }
    // Slow items: every thread starts on its own slice, so item k * count / n runs on thread k.
    // The caller starts at once, so item 0 is always its; a worker could be woken later than the
    // 50 ms the others take over their slices only on a machine stalled for all five jobs.
    ThreadPool pool(3);
    int jobs_in_slice_order = 0;
    for (int job = 0; job < 5; ++job) {
        std::vector<unsigned> ran_on(30, 99);
        pool.parallel_for(ran_on.size(), [&](std::size_t i, unsigned thread) {
            ran_on[i] = thread;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        });
        EXPECT_EQ(ran_on[0], 0u) << "job " << job;
        jobs_in_slice_order += ran_on[0] == 0 && ran_on[10] == 1 && ran_on[20] == 2;
    }
    EXPECT_GT(jobs_in_slice_order, 0);
}

TEST(ThreadPool, AnExceptionReachesTheCallerAndThePoolGoesOn) {
    ThreadPool pool(2);
    EXPECT_THROW(pool.parallel_for(100,
                                   [](std::size_t i) {
                                       if (i == 37) throw std::runtime_error("item 37");
                                   }),
                 std::runtime_error);
    std::atomic<int> runs{0};
    pool.parallel_for(100, [&](std::size_t) { runs.fetch_add(1, std::memory_order_relaxed); });
    EXPECT_EQ(runs.load(), 100);
}

// Jobs back to back find the workers awake; jobs after a pause longer than the spin find them
// asleep. Both must finish every item, and a sum over the items must see every write.
TEST(ThreadPool, JobsBackToBackAndAfterTheWorkersSleep) {
    ThreadPool pool(2);
    std::vector<long> values(4096);
    for (int job = 0; job < 300; ++job) {
        pool.parallel_for(values.size(), [&](std::size_t i) { values[i] = job + static_cast<long>(i); });
        long sum = 0;
        for (long v : values) sum += v;
        const auto n = static_cast<long>(values.size());
        ASSERT_EQ(sum, job * n + n * (n - 1) / 2) << "job " << job;
        if (job % 50 == 49) std::this_thread::sleep_for(ThreadPool::kSpin * 5);
    }
}

}  // namespace
}  // namespace tessera
