// Rows of an image shared among threads. Each row is claimed from a counter by whichever
// thread is free; every pixel's result depends on the pixel alone (its samples are seeded by
// it), so the image is the same for any number of threads. A failure in a worker (a NaN
// colour, memory that ran out) is carried back and rethrown on the calling thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace raystep {

inline int default_threads()
{
    const unsigned n = std::thread::hardware_concurrency();
    return n == 0 ? 1 : static_cast<int>(std::min(n, 64u));
}

// Calls row(y, worker) for every y in [0, height), worker in [0, threads).
template <typename Row>
void for_each_row(int height, int threads, Row&& row)
{
    threads = std::max(1, std::min(threads, height));
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto work = [&](int worker) {
        try {
            for (int y = next++; y < height; y = next++) row(y, worker);
        } catch (...) {
            const std::lock_guard lock(failure_mutex);
            if (!failure) failure = std::current_exception();
            next = height;  // the others stop at their next row
        }
    };
    if (threads == 1) {
        work(0);
    } else {
        std::vector<std::thread> pool;
        pool.reserve(static_cast<std::size_t>(threads));
        try {
            for (int i = 0; i < threads; ++i) pool.emplace_back(work, i);
        } catch (...) {  // a thread the system would not start: stop the others, then report
            next = height;
            for (std::thread& t : pool) t.join();
            throw;
        }
        for (std::thread& t : pool) t.join();
    }
    if (failure) std::rethrow_exception(failure);
}

}  // namespace raystep
