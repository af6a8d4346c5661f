// The render threads, started once and kept: a frame hands them one job and waits for it.
// Starting threads for every frame costs tens of microseconds each (the system creates a stack
// and schedules it), which at a few milliseconds a frame is several per cent, and a new thread
// starts with cold caches. Kept threads wait for the next job: a short spin, then asleep.
#pragma once

#include <pthread.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace raystep::fast {

class Workers {
public:
    // `count` workers in all: the calling thread is worker 0, so count - 1 threads start.
    // With `pin`, worker i runs on CPU i (modulo the CPUs there are): the bench pins.
    Workers(int count, bool pin) : count_(count < 1 ? 1 : count), pin_(pin)
    {
        threads_.reserve(static_cast<std::size_t>(count_ - 1));
        for (int id = 1; id < count_; ++id) threads_.emplace_back([this, id] { serve(id); });
    }
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;
    ~Workers()
    {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            stopping_.store(true);
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }

    int count() const { return count_; }

    // Runs job(id) on every worker, id = 0 .. count()-1, and returns when all have finished.
    // One frame at a time: run() is not called from two threads at once.
    void run(const std::function<void(int)>& job)
    {
        pin_caller();
        if (count_ == 1) {  // no other thread: no locks, no waiting
            job(0);
            return;
        }
        job_ = &job;
        busy_.store(count_ - 1);
        {
            // Under the lock, so that a worker about to sleep sees the new job or is woken.
            const std::lock_guard<std::mutex> lock(mutex_);
            generation_.fetch_add(1);
        }
        wake_.notify_all();
        job(0);
        wait_until([this] { return busy_.load() == 0; }, done_);
        job_ = nullptr;
    }

    static int cpus()
    {
        const unsigned n = std::thread::hardware_concurrency();
        return n == 0 ? 1 : static_cast<int>(n);
    }

private:
    void serve(int id)
    {
        if (pin_) pin_to_cpu(id);
        std::uint64_t seen = 0;
        for (;;) {
            wait_until([&] { return stopping_.load() || generation_.load() != seen; }, wake_);
            if (stopping_.load()) return;
            seen = generation_.load();
            (*job_)(id);
            if (busy_.fetch_sub(1) == 1) {  // the last one out wakes the caller
                { const std::lock_guard<std::mutex> lock(mutex_); }
                done_.notify_one();
            }
        }
    }

    // Waits until ready() holds: first a short spin (a frame of a live window follows the last
    // within microseconds, far sooner than a sleeping thread wakes), then asleep on `cv`.
    template <typename Ready>
    void wait_until(Ready&& ready, std::condition_variable& cv)
    {
        for (int spin = 0; spin < kSpins; ++spin) {
            if (ready()) return;
            pause();
        }
        std::unique_lock<std::mutex> lock(mutex_);
        cv.wait(lock, ready);
    }

    static void pause()
    {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();  // tells the core this is a spin: less power, no false ordering stall
#endif
    }

    // With `pin`, the calling thread is worker 0 and runs on CPU 0 from its first job on.
    void pin_caller()
    {
        if (pin_ && !caller_pinned_) {
            pin_to_cpu(0);
            caller_pinned_ = true;
        }
    }

    static void pin_to_cpu(int id)
    {
        cpu_set_t set;
        CPU_ZERO(&set);
        CPU_SET(static_cast<unsigned>(id % cpus()), &set);
        pthread_setaffinity_np(pthread_self(), sizeof set, &set);  // best effort
    }

    const int count_;
    const bool pin_;
    bool caller_pinned_ = false;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    static constexpr int kSpins = 1000;  // about 20 microseconds on this machine
    const std::function<void(int)>* job_ = nullptr;  // published by generation_'s increment
    std::atomic<std::uint64_t> generation_{0};  // one more for every job
    std::atomic<int> busy_{0};                   // workers still running this job
    std::atomic<bool> stopping_{false};
    std::vector<std::thread> threads_;
};

}  // namespace raystep::fast
