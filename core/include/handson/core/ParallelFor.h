#pragma once
// Independent runs (trials, replays) spread over threads: each index once, results written by
// index, so that what comes out does not depend on the thread count.

#include <algorithm>
#include <atomic>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace handson {

/// Calls task(i) for every i in [0, count) on `jobs` threads (0 or less: the machine's cores;
/// the calling thread is one of them), each index exactly once. `after` (may be empty) is told
/// how many are done after each, one call at a time.
template <class Task>
void parallelFor(long count, int jobs, Task&& task,
                 const std::function<void(long done)>& after = {}) {
    if (jobs <= 0) jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::atomic<long> next{0}, done{0};
    std::mutex report;
    auto work = [&] {
        for (long i = next++; i < count; i = next++) {
            task(i);
            const long n = ++done;
            if (after) {
                std::lock_guard<std::mutex> lock(report);
                after(n);
            }
        }
    };
    std::vector<std::thread> threads;
    for (int j = 1; j < jobs; ++j)
        threads.emplace_back(work);
    work();
    for (std::thread& t : threads)
        t.join();
}

}  // namespace handson
