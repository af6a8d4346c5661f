// What chapter 11 measures besides frame rates (--lab): the ways to give a turning camera its
// primary directions, and how far averaging sRGB bytes is from averaging light.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "chapters/10_fast/renderer.hpp"
#include "chapters/11_live/live_view.hpp"
#include "chapters/11_live/paths.hpp"
#include "chapters/11_live/refine.hpp"
#include "common/shell/report.hpp"

namespace raystep::live {

//! region recompute_table
// The other way to a turned table: every direction worked out again in the world and
// normalised, a square root per pixel.
inline void recompute_table(int width, int height, float focal, const glm::mat3& turn, fast::DirectionTableSoA& to)
{
    const float f = focal_pixels(focal, width);
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const vec3 d = glm::normalize(turn * vec3(static_cast<float>(i - width / 2), static_cast<float>(j - height / 2), f));
            const std::size_t k = static_cast<std::size_t>(j * to.stride + i);
            to.x[k] = d.x;
            to.y[k] = d.y;
            to.z[k] = d.z;
        }
}
//! endregion

struct TableTimes {
    double turn_ms = 0, recompute_ms = 0;  // the whole table alone, one thread
    double frame_turned_ms = 0, frame_no_table_ms = 0, frame_08_ms = 0;  // whole frames
};

// `rounds` frames of the orbit, each way in turn, medians.
inline TableTimes time_tables(const Scene& scene, int width, int height, fast::Settings settings, int rounds)
{
    const Camera camera{.width = width, .height = height};
    const fast::DirectionTableSoA seed(camera);
    fast::DirectionTableSoA world = seed;
    fast::Settings no_table = settings;
    no_table.direction_table = false;
    fast::Renderer with(scene, camera, settings), without(scene, camera, no_table);
    const fast::Renderer fixed(scene, camera, settings);
    Image image(width, height);
    std::vector<double> turn, recompute, frame_with, frame_without, frame_08;
    for (int r = 0; r <= rounds; ++r) {  // round 0 warms up
        const LookCamera c = orbit_camera(r);
        const glm::mat3 m = turn_of(c);
        Counters counters;
        Stopwatch a;
        fast::turn_table(seed, m, world);
        const double t_turn = a.elapsed_ms();
        Stopwatch b;
        recompute_table(width, height, c.focal, m, world);
        const double t_recompute = b.elapsed_ms();
        Stopwatch e;
        with.set_view(c.position, m);
        with.render(image, counters);
        const double t_with = e.elapsed_ms();
        Stopwatch g;
        without.set_view(c.position, m);
        without.render(image, counters);
        const double t_without = g.elapsed_ms();
        Stopwatch h;
        fixed.render(image, counters);
        const double t_08 = h.elapsed_ms();
        if (r == 0) continue;
        turn.push_back(t_turn);
        recompute.push_back(t_recompute);
        frame_with.push_back(t_with);
        frame_without.push_back(t_without);
        frame_08.push_back(t_08);
    }
    return {median(turn), median(recompute), median(frame_with), median(frame_without), median(frame_08)};
}

// What the window could do instead of averaging light: average the bytes.
class ByteAverage {
public:
    ByteAverage(int width, int height) : sums_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3, 0) {}

    void add(const Image& frame)
    {
        for (std::size_t i = 0; i < sums_.size(); ++i) sums_[i] += frame.bytes()[i];
        ++frames_;
    }

    std::uint8_t byte(std::size_t i) const  // rounded to nearest
    {
        return static_cast<std::uint8_t>((sums_[i] + frames_ / 2) / frames_);
    }

private:
    std::vector<std::uint32_t> sums_;
    std::uint32_t frames_ = 0;
};

struct AverageGap {
    double share_off = 0;  // of the channels, where the two averages differ
    int most_levels = 0;
};

// `passes` refinement frames of the seed's view averaged as linear light (what the window
// does) and as bytes.
inline AverageGap averaging_gap(const Scene& scene, int width, int height, fast::Settings settings, int passes)
{
    fast::Renderer renderer(scene, Camera{.width = width, .height = height}, settings);
    Accumulator light(width, height);
    ByteAverage bytes(width, height);
    Image frame(width, height), average(width, height);
    for (int pass = 0; pass < passes; ++pass) {
        renderer.set_camera_table(camera_table(width, height, kSeedFocal, pass_offset(pass)));
        Counters counters;
        renderer.render(frame, counters);
        bytes.add(frame);
        light.add(frame);
    }
    light.develop(average);
    AverageGap gap;
    std::uint64_t off = 0;
    const std::vector<std::uint8_t>& b = average.bytes();
    for (std::size_t i = 0; i < b.size(); ++i) {
        const int d = std::abs(static_cast<int>(b[i]) - static_cast<int>(bytes.byte(i)));
        off += d > 0 ? 1 : 0;
        gap.most_levels = std::max(gap.most_levels, d);
    }
    gap.share_off = static_cast<double>(off) / static_cast<double>(b.size());
    return gap;
}

}  // namespace raystep::live
