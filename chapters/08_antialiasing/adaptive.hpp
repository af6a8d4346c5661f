// Adaptive sampling: one ray a pixel first, then more only where the picture needs them.
// A pixel is refined when its neighbourhood (itself and the eight pixels around it) spans
// more than `threshold` sRGB levels in some channel, as the viewer would see it after the
// display encode; a refined pixel gets 4 more stratified samples, then 16 (then 64 and 256,
// with more rounds), until it settles: the round's samples span no more than the threshold,
// and the round moved the pixel by no more than half of it.
// A flat region never spans the threshold, so it keeps its one ray a pixel; a feature too
// thin for any of those first rays to hit leaves no trace to refine, which is where this
// fails (chapters/08_antialiasing/scenes.hpp has a scene of such features).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "chapters/08_antialiasing/uniform.hpp"
#include "common/image/image.hpp"

namespace raystep {

//! region adaptive_settings
struct AdaptiveSettings {
    int threshold = 4;  // sRGB levels: a neighbourhood spanning more is refined
    int rounds = 2;     // rounds of refinement: 4, then 16 more samples a pixel
};
//! endregion

struct AdaptiveStats {
    std::uint64_t pixels_refined = 0;        // pixels given more than their first ray
    std::vector<std::uint64_t> histogram;    // [r]: pixels that stopped after round r
    std::vector<int> rays;                   // camera rays each pixel received, row-major
};

// The samples a pixel gets in round r (r = 1, 2, ...): 4^r, a stratified square.
inline int round_samples(int round) { return 1 << (2 * round); }

namespace detail {

using Levels = std::array<int, 3>;

inline std::vector<Levels> film_levels(const Film& film)
{
    static const SrgbTable srgb;
    std::vector<Levels> levels(static_cast<std::size_t>(film.width()) * static_cast<std::size_t>(film.height()));
    for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
            const vec3 c = film.mean(x, y);
            levels[static_cast<std::size_t>(y * film.width() + x)] = {srgb.byte(c.r), srgb.byte(c.g), srgb.byte(c.b)};
        }
    return levels;
}

//! region needs_samples
// True when the 3 x 3 neighbourhood of (x, y) spans more than `threshold` levels in a channel.
inline bool spans_threshold(const std::vector<Levels>& levels, int w, int h, int x, int y, int threshold)
{
    for (int c = 0; c < 3; ++c) {
        int lo = 255, hi = 0;
        for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1); ++ny)
            for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1); ++nx) {
                const int v = levels[static_cast<std::size_t>(ny * w + nx)][static_cast<std::size_t>(c)];
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        if (hi - lo > threshold) return true;
    }
    return false;
}
//! endregion

// The range of a pixel's samples, in display levels (the largest over the channels).
struct Spread {
    Levels lo{255, 255, 255};
    Levels hi{0, 0, 0};
    void add(const vec3& linear)
    {
        static const SrgbTable srgb;
        const Levels v{srgb.byte(linear.r), srgb.byte(linear.g), srgb.byte(linear.b)};
        for (std::size_t c = 0; c < 3; ++c) {
            lo[c] = std::min(lo[c], v[c]);
            hi[c] = std::max(hi[c], v[c]);
        }
    }
    int span() const { return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}); }
};

inline int largest_change(const Levels& a, const Levels& b)
{
    return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

}  // namespace detail

//! region render_adaptive
inline void render_adaptive(const View& view, const AdaptiveSettings& settings, int threads,
                            Film& film, Counters& tally, AdaptiveStats& stats)
{
    const int w = view.camera.width, h = view.camera.height;
    const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
    std::vector<Counters> tallies(static_cast<std::size_t>(std::max(1, threads)));
    // Round 0: one ray through every pixel's centre.
    for_each_row(h, threads, [&](int y, int worker) {
        for (int x = 0; x < w; ++x)
            film.add(x, y, sample(view, x, y, Offset{}, 1.0f, tallies[static_cast<std::size_t>(worker)]));
    });
    std::vector<detail::Levels> levels = detail::film_levels(film);
    std::vector<std::uint8_t> active(pixels, 0), last_round(pixels, 0), varied(pixels, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            active[static_cast<std::size_t>(y * w + x)] = detail::spans_threshold(levels, w, h, x, y, settings.threshold);

    std::vector<std::vector<Offset>> offsets(tallies.size());
    for (int round = 1; round <= settings.rounds; ++round) {
        for_each_row(h, threads, [&](int y, int worker) {
            std::vector<Offset>& pixel = offsets[static_cast<std::size_t>(worker)];
            for (int x = 0; x < w; ++x) {
                if (!active[static_cast<std::size_t>(y * w + x)]) continue;
                Random random = pixel_random(x, y, round);
                pixel_offsets(Pattern::stratified, round_samples(round), random, pixel);
                const float spacing = 1.0f / static_cast<float>(1 << round);
                detail::Spread spread;
                for (const Offset& o : pixel) {
                    const vec3 c = sample(view, x, y, o, spacing, tallies[static_cast<std::size_t>(worker)]);
                    film.add(x, y, c);
                    spread.add(c);
                }
                varied[static_cast<std::size_t>(y * w + x)] = spread.span() > settings.threshold;
            }
        });
        // A pixel has settled when this round's samples all look alike (they span no more
        // than the threshold) and the round moved its value by no more than half of it.
        const std::vector<detail::Levels> now = detail::film_levels(film);
        for (std::size_t i = 0; i < pixels; ++i) {
            if (!active[i]) continue;
            last_round[i] = static_cast<std::uint8_t>(round);
            active[i] = varied[i] || 2 * detail::largest_change(now[i], levels[i]) > settings.threshold;
        }
        levels = now;
    }
    for (const Counters& t : tallies) tally += t;

    stats = AdaptiveStats{};
    stats.histogram.assign(static_cast<std::size_t>(settings.rounds) + 1, 0);
    stats.rays.resize(pixels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t i = static_cast<std::size_t>(y * w + x);
            stats.rays[i] = film.count(x, y);
            ++stats.histogram[last_round[i]];
            stats.pixels_refined += last_round[i] > 0 ? 1 : 0;
        }
}
//! endregion

// The rays a pixel gets if it stops after round r: 1 + 4 + ... + 4^r.
inline int rays_after_round(int round)
{
    int rays = 1;
    for (int r = 1; r <= round; ++r) rays += round_samples(r);
    return rays;
}

}  // namespace raystep
