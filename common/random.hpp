// Random numbers that are the same on every machine: std::mt19937's sequence is fixed by the
// C++ standard, while std::uniform_real_distribution's mapping is not, so we map bits ourselves.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "common/vec.hpp"

namespace raystep {

class Random {
public:
    explicit Random(std::uint32_t seed) : engine_(seed) {}

    // Uniform in [0, 1), with 53 random bits.
    double uniform()
    {
        const std::uint64_t hi = engine_() >> 5, lo = engine_() >> 6;  // 27 + 26 bits
        return static_cast<double>((hi << 26) | lo) * 0x1p-53;
    }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    // Spread evenly over the orders of magnitude between lo and hi (both > 0).
    double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }

    // A direction spread evenly over the sphere: z uniform in [-1, 1], the angle around uniform.
    dvec3 unit_vector()
    {
        const double z = uniform(-1.0, 1.0);
        const double phi = uniform(0.0, 6.283185307179586);
        const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
        return {s * std::cos(phi), s * std::sin(phi), z};
    }

private:
    std::mt19937 engine_;
};

}  // namespace raystep
