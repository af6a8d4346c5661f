// Seeded random numbers that are the same on every machine and with every compiler: the
// generator is splitmix64 (S. Vigna; a fixed sequence of integer operations), and the mapping
// to doubles is ours, since std::uniform_real_distribution's is left to each library.
// Careful: the order in which C++ evaluates function arguments (and the operands of * or +)
// is unspecified, so two draws must never share one expression; give each its own statement.
#pragma once

#include <cmath>
#include <cstdint>

#include "common/maths/vec.hpp"

namespace raystep {

class Random {
public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    std::uint64_t next()  // splitmix64
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double log_uniform(double lo, double hi) { return lo * std::pow(hi / lo, uniform()); }
    // Uniform float in [lo, hi) from the top 24 bits, each step exact in float: for scenes
    // built in float, the same on every machine.
    float uniform_float(float lo, float hi)
    {
        const float u = static_cast<float>(next() >> 40) * (1.0f / 16777216.0f);
        return lo + (hi - lo) * u;
    }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
    dvec3 unit_vector()
    {
        while (true) {
            const double x = uniform(-1, 1);
            const double y = uniform(-1, 1);
            const double z = uniform(-1, 1);
            const dvec3 v(x, y, z);
            const double l2 = glm::dot(v, v);
            if (l2 > 1e-4 && l2 <= 1.0) return v / std::sqrt(l2);
        }
    }
    dvec3 in_ball(double radius)
    {
        const dvec3 direction = unit_vector();
        return direction * (radius * std::cbrt(uniform()));
    }

private:
    std::uint64_t state_;
};

}  // namespace raystep
