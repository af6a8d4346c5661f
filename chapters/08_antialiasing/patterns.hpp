// Where in a pixel the samples go. A pixel is the square [x, x+1) x [y, y+1) of the screen
// (chapter 01's camera puts pixel (x, y)'s one ray at the corner (x, y)); a sample is an
// offset (u, v) in [0, 1)^2 from that corner, so (0.5, 0.5) is the pixel's centre.
//
//   grid        n = k*k offsets at the centres of a k x k grid of cells: the same in every
//               pixel, so a pattern finer than the grid still aliases, only less.
//   stratified  one offset drawn at random inside each of the k x k cells ("jittered"):
//               the cells keep the samples spread, the jitter turns aliasing into noise.
//   halton      the first n points of the Halton sequence in bases 2 and 3, shifted by a
//               random offset per pixel (wrapping round the square): evenly spread for any
//               n, not only squares.
// Every random draw comes from a generator seeded by the pixel alone, so an image is the
// same whichever thread draws which pixel.
#pragma once

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/maths/random.hpp"

namespace raystep {

struct Offset {
    float u = 0.5f;
    float v = 0.5f;
};

enum class Pattern { grid, stratified, halton };

// The side of the k x k grid for n samples, or 0 when n is not a square.
inline int grid_side(int n)
{
    const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(n))));
    return k * k == n ? k : 0;
}

// A generator for pixel (x, y) of pass `pass`: splitmix64 mixes the seed, so neighbouring
// pixels draw unrelated numbers.
inline Random pixel_random(int x, int y, int pass)
{
    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(y)) << 32) |
                              static_cast<std::uint32_t>(x);
    Random mix(key ^ (static_cast<std::uint64_t>(pass) * 0xd1b54a32d192ed03ull));
    return Random(mix.next());
}

// The radical inverse of i in `base`: the digits of i mirrored behind the point (Halton, 1960).
inline float radical_inverse(std::uint32_t i, std::uint32_t base)
{
    double inverse = 1.0 / base, scale = inverse, value = 0.0;
    for (; i > 0; i /= base, scale *= inverse) value += static_cast<double>(i % base) * scale;
    return static_cast<float>(value);
}

inline float wrap(float t) { return t >= 1.0f ? t - 1.0f : t; }

//! region patterns
// Fills `out` with n offsets of `pattern` for the pixel whose generator is `random`.
inline void pixel_offsets(Pattern pattern, int n, Random& random, std::vector<Offset>& out)
{
    out.resize(static_cast<std::size_t>(n));
    if (pattern == Pattern::halton) {
        const float shift_u = random.uniform_float(0.0f, 1.0f);
        const float shift_v = random.uniform_float(0.0f, 1.0f);
        for (int i = 0; i < n; ++i)
            out[static_cast<std::size_t>(i)] = {wrap(radical_inverse(static_cast<std::uint32_t>(i), 2) + shift_u),
                                                wrap(radical_inverse(static_cast<std::uint32_t>(i), 3) + shift_v)};
        return;
    }
    const int k = grid_side(n);
    if (k == 0) throw std::logic_error(std::to_string(n) + " samples do not make a square grid");
    const float cell = 1.0f / static_cast<float>(k);
    for (int j = 0; j < k; ++j) {
        for (int i = 0; i < k; ++i) {
            float du = 0.5f, dv = 0.5f;  // grid: the middle of the cell
            if (pattern == Pattern::stratified) {
                du = random.uniform_float(0.0f, 1.0f);  // two statements: two draws in order
                dv = random.uniform_float(0.0f, 1.0f);
            }
            out[static_cast<std::size_t>(j * k + i)] = {(static_cast<float>(i) + du) * cell,
                                                        (static_cast<float>(j) + dv) * cell};
        }
    }
}
//! endregion

}  // namespace raystep
