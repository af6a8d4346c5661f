// What the bench measures the machine with: the FLOPs a ray-sphere test must pay, the peak
// FLOP rate (measured with chains of FMAs, or nominal), the clock, and memory in use.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#if defined(__AVX512F__) || defined(__AVX2__)
#include <immintrin.h>
#endif

#include "common/shell/report.hpp"

namespace raystep::bench {

// FLOPs of one ray-sphere test up to the discriminant's sign (packet.hpp, intersect_lanes): the
// part every pair must pay. f = o - c: 3; b' = f.d: 5; b'/a: 1; f - (b'/a) d: 6; |f_perp|^2: 5;
// r^2 - that: 1; times a: 1. A hit adds 10 more (sqrt, q, c = f.f - r^2, two divisions).
inline constexpr double kFlopsPerTest = 22.0;

inline double resident_mb()
{
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * 4096.0 / (1024.0 * 1024.0);
}

// The clock /proc/cpuinfo reports. In a virtual machine this is often the base clock, well
// below what a busy core runs at (measured_clock_mhz).
inline double cpu_mhz()
{
    std::ifstream info("/proc/cpuinfo");
    std::string line;
    while (std::getline(info, line))
        if (line.rfind("cpu MHz", 0) == 0) return std::stod(line.substr(line.find(':') + 1));
    return 0.0;
}

// The clock a busy core runs at, measured: a chain of dependent integer adds, one a cycle on
// every x86-64 core (each waits for the one before, so no core can go faster), timed over a
// few tens of milliseconds, best of 3. 0 on other machines.
inline double measured_clock_mhz()
{
#if defined(__x86_64__)
    constexpr long kIterations = 5'000'000;  // 8 adds each: 40 million cycles
    double best = 0.0;
    for (int round = 0; round < 3; ++round) {
        std::uint64_t x = 0;
        Stopwatch watch;
        for (long i = 0; i < kIterations; ++i)
            asm volatile("add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
                         "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
                         : "+r"(x));
        const double seconds = watch.elapsed_ms() / 1000.0;
        if (x == 8 * static_cast<std::uint64_t>(kIterations) && seconds > 0.0)
            best = std::max(best, 8.0 * kIterations / seconds / 1e6);
    }
    return best;
#else
    return 0.0;
#endif
}

// One register of floats and its fused multiply-add, for the peak measurement below: 512 bits
// with AVX-512, 256 with AVX2 and FMA; none below, where only the nominal figure is given.
#if defined(__AVX512F__)
#define RAYSTEP_PEAK_FMA 1
using PeakRegister = __m512;
inline PeakRegister peak_splat(float v) { return _mm512_set1_ps(v); }
inline PeakRegister peak_fma(PeakRegister a, PeakRegister b, PeakRegister c) { return _mm512_fmadd_ps(a, b, c); }
#elif defined(__AVX2__) && defined(__FMA__)
#define RAYSTEP_PEAK_FMA 1
using PeakRegister = __m256;
inline PeakRegister peak_splat(float v) { return _mm256_set1_ps(v); }
inline PeakRegister peak_fma(PeakRegister a, PeakRegister b, PeakRegister c) { return _mm256_fmadd_ps(a, b, c); }
#endif

// Peak single-precision rate with `threads` threads, measured: 12 independent chains of FMAs on
// whole registers per thread (2 FLOPs per lane each), best of 3. Without AVX2 and FMA at compile
// time it returns 0, and the nominal figure is used instead (see nominal_peak).
inline double measured_peak_gflops(int threads)
{
#if defined(RAYSTEP_PEAK_FMA)
    constexpr long kIterations = 4'000'000;
    constexpr int kRegisterLanes = static_cast<int>(sizeof(PeakRegister) / sizeof(float));
    auto kernel = [](float seed) {
        PeakRegister acc[12];
        for (int i = 0; i < 12; ++i) acc[i] = peak_splat(seed + static_cast<float>(i));
        const PeakRegister m = peak_splat(0.999999f), a = peak_splat(1e-7f);
        for (long k = 0; k < kIterations; ++k)
            for (int i = 0; i < 12; ++i) acc[i] = peak_fma(acc[i], m, a);
        float total = 0.0f;
        for (const PeakRegister& r : acc) {
            float lanes[kRegisterLanes];
            std::memcpy(lanes, &r, sizeof lanes);
            for (float v : lanes) total += v;
        }
        return total;
    };
    double best = 0.0;
    for (int round = 0; round < 3; ++round) {
        std::vector<std::thread> pool;
        std::vector<float> sink(static_cast<std::size_t>(threads));
        Stopwatch watch;
        for (int t = 0; t < threads; ++t)
            pool.emplace_back([&, t] { sink[static_cast<std::size_t>(t)] = kernel(static_cast<float>(t)); });
        for (auto& th : pool) th.join();
        const double seconds = watch.elapsed_ms() / 1000.0;
        const double flops = static_cast<double>(threads) * kIterations * 12.0 * kRegisterLanes * 2.0;
        if (sink[0] != 12345.0f) best = std::max(best, flops / seconds / 1e9);
    }
    return best;
#else
    (void)threads;
    return 0.0;
#endif
}

// What the CPU could do on paper: clock x 16 lanes (AVX-512) or 8 (AVX2) x 2 (an FMA is two
// FLOPs) x 2 FMA units of a whole register each. That holds for Intel server cores since
// Skylake-SP and for AMD's Zen 5; Zen 4 does a 512-bit FMA in two halves, so there the figure
// is twice what the core can do, and the measured peak is the one to trust. `mhz` is the
// measured clock, or /proc/cpuinfo's where none was measured.
inline double nominal_peak_gflops(int threads, double mhz)
{
#if defined(__AVX512F__)
    const double lanes = 16.0;
#elif defined(__AVX__)
    const double lanes = 8.0;
#else
    const double lanes = 4.0;
#endif
    return threads * mhz / 1000.0 * lanes * 2.0 * 2.0;
}

}  // namespace raystep::bench
