// The chapter's frame drawn two other ways beside the tree's one ray at a time, each with its
// tests, its time and whether it drew the same picture: chapter 06's loop over every object
// (what the tree buys), and the packets of packet_render.hpp (what a register's width of rays
// at once buys); and the boxes picture's figures.
#pragma once

#include <string>

#include "chapters/06_shadows/shadows.hpp"
#include "chapters/12_triangles/boxes_picture.hpp"
#include "chapters/12_triangles/packet_render.hpp"
#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "common/image/compare.hpp"
#include "common/shell/report.hpp"

namespace raystep {

// What the tree buys: the same scene drawn small by chapter 06's loop, every object for every
// ray, and through the tree; the same bytes, the tests and the times side by side.
inline void report_loop_against_tree(Report& report, const Scene& scene, const SceneBvh& bvh)
{
    Camera small;
    small.width = 32;
    small.height = 24;
    const DirectionTable table(small);
    Image loop(small.width, small.height), tree_image(small.width, small.height);
    Counters loop_counters, tree_counters;
    TreeCounters tree;
    const Timing loop_time = time_runs(1, [&] { render_shadowed(scene, small, table, loop, loop_counters); });
    const Timing tree_time =
        time_runs(1, [&] { render_with_bvh(scene, bvh, small, table, tree_image, tree_counters, tree); });
    report.heading("the same scene at 32x24: chapter 06's loop over every object, and the tree");
    report.count("loop_tests", "loop: intersection tests", loop_counters.intersection_tests);
    report.count("tree_tests", "tree: intersection tests", tree_counters.intersection_tests);
    report.text("loop_same_image", "the same image", loop.bytes() == tree_image.bytes() ? "yes" : "no");
    report.measured("loop_ms", "loop: render time", loop_time.median_ms, "ms");
    report.measured("tree_ms", "tree: render time", tree_time.median_ms, "ms");
    report.measured("loop_over_tree", "loop / tree time", loop_time.median_ms / tree_time.median_ms, "x");
}

// One renderer of packets on `threads` threads (0: every core): its last frame of `frames`.
struct PacketRun {
    Image image;
    Counters counters;
    Timing timing;
    int threads = 0;
};

inline PacketRun run_packets(const Scene& scene, const Camera& camera, const CornerNormals& normals, int threads,
                             int frames)
{
    const PacketRenderer packets(scene, camera, threads, &normals);
    PacketRun run{Image(camera.width, camera.height), {}, {}, packets.threads()};
    run.timing = time_runs(frames, [&] {
        run.counters = Counters{};
        packets.render(run.image, run.counters);
    });
    return run;
}

// The same frame in packets, on one thread and on every core, against the one drawn a ray at a
// time: the pixels where the two differ, the rays each traced, and the times.
inline void report_packets(Report& report, const Scene& scene, const Camera& camera, const CornerNormals& normals,
                           const Image& one_ray, const Counters& one_ray_counts, const Timing& one_ray_time,
                           int frames)
{
    const PacketRun one = run_packets(scene, camera, normals, 1, frames);
    const PacketRun all = run_packets(scene, camera, normals, 0, frames);
    report.heading("the same frame in packets, " + std::to_string(simd::kLanes) + " lanes");
    const PixelDifferences d = compare_pixels(one.image, one_ray);
    report.count("packets_differing", "pixels unlike one ray at a time's", d.differing);
    report.json_only("packets_levels", d.largest);
    const bool same_rays = one.counters.primary_rays == one_ray_counts.primary_rays &&
                           one.counters.shadow_rays == one_ray_counts.shadow_rays;
    report.text("packets_same_rays", "the same camera and shadow rays", same_rays ? "yes" : "no");
    report.measured("packets_1_ms", "1 thread: render time", one.timing.median_ms, "ms");
    report.measured("packets_1_speedup", "1 thread: one ray at a time / packets",
                    one_ray_time.median_ms / one.timing.median_ms, "x");
    // "every core", not their number: the page's report is compared on other machines.
    report.measured("packets_all_ms", "every core: render time", all.timing.median_ms, "ms");
    report.json_only("packets_threads", all.threads);
}

// The boxes picture's figures (boxes_picture.hpp), under the render's lines.
inline void report_boxes_picture(Report& report, const BoxesPicture& p)
{
    report.number("camera_boxes_per_ray", "camera rays: boxes tested per ray",
                  p.rays ? static_cast<double>(p.boxes) / static_cast<double>(p.rays) : 0.0, "", 4);
    report.count("camera_boxes_most", "camera rays: the most one tested", p.most);
}

}  // namespace raystep
