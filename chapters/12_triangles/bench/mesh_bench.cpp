// mesh_bench: chapter 12's tree over a mesh (mesh_bvh.hpp) beside Intel Embree 3's on the same
// mesh and the same rays: the build (ours against rtcCommitScene, at 1 thread and at 2), the
// memory each holds, and the trace of the camera rays (closest hits: ours one ray at a time and
// in packets, rtcIntersect1, rtcIntersect16) and of the shadow rays from those hits to a light
// (ours both ways, rtcOccluded1, rtcOccluded16), at 1 and 2 threads; then the crossover table
// of small meshes, loop against tree (bench/crossover.hpp). Only the search is timed: shading costs every row the
// same. Protocol as chapter 10's bench: a warm-up, then --rounds rounds in which every row runs
// once in turn (interleaved, so a slow spell on a shared machine hits them all), threads
// pinned; the median is printed, and each Embree answer is held against ours.
// The meshes, by name (bench/bench_meshes.hpp): wuson, icosphereN, terrainN.
// docs/performance.md holds a table.
#include <algorithm>
#include <functional>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "chapters/10_fast/bench/machine.hpp"
#include "chapters/10_fast/bench/table_text.hpp"
#include "chapters/10_fast/memory.hpp"
#include "chapters/12_triangles/bench/bench_meshes.hpp"
#include "chapters/12_triangles/bench/crossover.hpp"
#include "chapters/12_triangles/bench/mesh_rays.hpp"
#include "common/shell/atomic_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/report.hpp"

using namespace raystep;
using namespace raystep::bench;

namespace {

struct BenchOptions {
    Options options;
    std::string meshes = "wuson,icosphere8,terrain1415";
    int rounds = 5;
    bool quick = false;
};

bool parse(int argc, char** argv, BenchOptions& o)
{
    CommandLine cli("mesh_bench", "Times chapter 12's tree over a mesh against Embree 3's on the same rays.");
    cli.add_string("--meshes", &o.meshes, "LIST",
                   "comma-separated meshes: wuson, icosphereN (N <= 9), terrainN (N <= 2048) "
                   "(default wuson,icosphere8,terrain1415)");
    cli.add_int("--rounds", &o.rounds, 1, 1000, "timed rounds after the warm-up (default 5)");
    cli.add_switch("--quick", &o.quick, "one round, no warm-up (a smoke run, e.g. in CI)");
    if (!cli.parse(argc, argv, o.options)) return false;
    if (o.quick) o.rounds = 1;
    return true;
}

struct Row {
    std::string name, family;  // family: "ours", "rtc1", "rtc16"
    int threads;
    std::function<void()> run;
    std::vector<double> times;
};

// Runs every row once for the warm-up (not in a quick run), then `rounds` times in turn.
void time_rows(std::vector<Row>& rows, int rounds, bool quick, Progress& progress)
{
    for (int round = quick ? 0 : -1; round < rounds; ++round)
        for (Row& r : rows) {
            Stopwatch watch;
            r.run();
            if (round >= 0) r.times.push_back(watch.elapsed_ms());
            progress.advance();
        }
}

double median_of(const std::vector<Row>& rows, const std::string& family, int threads)
{
    for (const Row& r : rows)
        if (r.family == family && r.threads == threads) return median(r.times);
    return 0.0;
}

// One mesh's build and trace tables on stdout, and its object in the JSON.
void bench_mesh(const BenchMesh& m, const Camera& camera, const BenchOptions& o, int max_threads,
                std::ostringstream& json, bool first)
{
    const Mesh& mesh = m.mesh;
    const BoundingBox box = mesh_bounds(mesh);
    std::cout << "\nmesh " << m.name << ": " << Report::grouped(mesh.triangles.size()) << " triangles, "
              << Report::grouped(mesh.vertices.size()) << " corners, made in " << approx(m.made_ms, 0)
              << " ms, box (" << fixed(box.lo.x, 0) << ", " << fixed(box.lo.y, 0) << ", " << fixed(box.lo.z, 0)
              << ") to (" << fixed(box.hi.x, 0) << ", " << fixed(box.hi.y, 0) << ", " << fixed(box.hi.z, 0) << ")\n";
    // The builds, each a fresh tree every round.
    triangles::MeshBvh ours;
    std::vector<std::unique_ptr<EmbreeMesh>> embree(static_cast<std::size_t>(max_threads));
    std::vector<Row> builds;
    builds.push_back({"ours (binned SAH)", "ours", 1, [&] { ours = triangles::build_mesh_bvh(mesh); }, {}});
    for (int t = 1; t <= max_threads; ++t)
        builds.push_back({"Embree 3 (rtcCommitScene)", "embree", t, [&, t] {
                              auto& e = embree[static_cast<std::size_t>(t - 1)];
                              e.reset();
                              e = std::make_unique<EmbreeMesh>(mesh, t);
                              e->commit();
                          }, {}});
    Progress progress("mesh_bench: " + m.name, "step",
                      static_cast<std::uint64_t>(o.rounds + (o.quick ? 0 : 1)) * (builds.size() + 8u * static_cast<std::size_t>(max_threads)),
                      o.options.quiet);
    time_rows(builds, o.rounds, o.quick, progress);
    const double embree1 = median_of(builds, "embree", 1);
    const double ours_mb = static_cast<double>(bytes_of(ours)) / 1048576.0;
    const double embree_mb = embree[0]->bytes() / 1048576.0;
    std::cout << "  " << pad("build", 30, true) << pad("thr", 4) << pad("median ms", 11) << pad("memory MB", 11)
              << pad("x Embree 1t", 12) << "\n";
    for (const Row& r : builds)
        std::cout << "  " << pad(r.name, 30, true) << pad(std::to_string(r.threads), 4)
                  << pad(approx(median(r.times), 1), 11)
                  << pad(fixed(r.family == "ours" ? ours_mb : embree[static_cast<std::size_t>(r.threads - 1)]->bytes() / 1048576.0, 1), 11)
                  << pad(approx(embree1 / median(r.times), 2), 12) << "\n";
    const triangles::BvhStats stats = triangles::statistics(ours.bvh);

    // The rays, and the trace rows.
    const RaySet camera_set = camera_rays(camera);
    ClosestHits mine{std::vector<float>(camera_set.rays.size()), std::vector<int>(camera_set.rays.size())};
    triangles::TraversalCounters work;
    ours_closest(ours, camera_set, mine, 1, &work);
    const RaySet shadow_set = shadow_rays(camera_set, mine, mesh, m.light);
    ClosestHits theirs1 = mine, theirs16 = mine;
    std::vector<char> blocked1(shadow_set.rays.size()), blocked16 = blocked1;
    // Our rows keep their answers apart for each thread count, to be held against each other.
    const auto threads = static_cast<std::size_t>(max_threads);
    std::vector<ClosestHits> ours_by(threads, mine), packets_by(threads, mine);
    std::vector<std::vector<char>> blocked_by(threads, blocked1), blocked_packets_by(threads, blocked1);
    const std::string lanes = std::to_string(simd::kLanes) + "-ray packets";
    const EmbreeMesh& e = *embree[0];
    std::vector<Row> rows;
    for (int t = 1; t <= max_threads; ++t) {
        const auto k = static_cast<std::size_t>(t - 1);
        rows.push_back({"ours, closest hit", "ours", t, [&, t, k] { ours_closest(ours, camera_set, ours_by[k], t); }, {}});
        rows.push_back({"ours, " + lanes, "packets", t,
                        [&, t, k] { ours_closest_packets(ours, camera_set, packets_by[k], t); }, {}});
        rows.push_back({"rtcIntersect1", "rtc1", t, [&, t] { embree_closest(e, camera_set, theirs1, t, false); }, {}});
        rows.push_back({"rtcIntersect16", "rtc16", t, [&, t] { embree_closest(e, camera_set, theirs16, t, true); }, {}});
    }
    std::vector<Row> shadow_rows;
    for (int t = 1; t <= max_threads; ++t) {
        const auto k = static_cast<std::size_t>(t - 1);
        shadow_rows.push_back({"ours, anything in the way", "ours", t,
                               [&, t, k] { ours_occluded(ours, shadow_set, blocked_by[k], t); }, {}});
        shadow_rows.push_back({"ours, " + lanes, "packets", t,
                               [&, t, k] { ours_occluded_packets(ours, shadow_set, blocked_packets_by[k], t); }, {}});
        shadow_rows.push_back({"rtcOccluded1", "rtc1", t, [&, t] { embree_occluded(e, shadow_set, blocked1, t, false); }, {}});
        shadow_rows.push_back({"rtcOccluded16", "rtc16", t, [&, t] { embree_occluded(e, shadow_set, blocked16, t, true); }, {}});
    }
    time_rows(rows, o.rounds, o.quick, progress);
    time_rows(shadow_rows, o.rounds, o.quick, progress);
    progress.clear();

    const std::int64_t hits = shadow_set.live();
    std::int64_t in_shadow = 0;
    for (const char b : blocked_by[0]) in_shadow += b;
    const double rays = static_cast<double>(camera_set.rays.size());
    std::cout << "  our tree: " << Report::grouped(static_cast<std::uint64_t>(stats.nodes)) << " nodes, depth "
              << stats.max_depth << ", SAH cost " << fixed(stats.sah_cost, 2) << "; per camera ray "
              << fixed(static_cast<double>(work.nodes_visited) / rays, 1) << " boxes and "
              << fixed(static_cast<double>(work.primitives_tested) / rays, 1) << " triangles tested\n";
    std::cout << "  camera rays: " << Report::grouped(camera_set.rays.size()) << " ("
              << Report::grouped(static_cast<std::uint64_t>(hits)) << " hit); shadow rays: "
              << Report::grouped(static_cast<std::uint64_t>(hits)) << " ("
              << Report::grouped(static_cast<std::uint64_t>(in_shadow)) << " blocked)\n";
    std::cout << "  " << pad("trace", 30, true) << pad("thr", 4) << pad("median ms", 11) << pad("Mrays/s", 10)
              << pad("x rtc16", 9) << "\n";
    json << (first ? "" : ",") << "\n    {\"mesh\": \"" << m.name << "\", \"triangles\": " << mesh.triangles.size()
         << ", \"corners\": " << mesh.vertices.size() << ", \"build_ms\": {\"ours\": " << median_of(builds, "ours", 1)
         << ", \"embree_1_thread\": " << embree1 << ", \"embree_2_threads\": " << median_of(builds, "embree", 2)
         << "}, \"memory_mb\": {\"ours\": " << ours_mb << ", \"embree\": " << embree_mb << "}, \"nodes\": " << stats.nodes
         << ", \"camera_rays\": " << camera_set.rays.size() << ", \"hits\": " << hits << ", \"blocked\": " << in_shadow
         << ", \"rows\": [";
    bool first_row = true;
    auto print_rows = [&](const std::vector<Row>& list, const char* kind, double count) {
        for (const Row& r : list) {
            const double med = median(r.times);
            const double x16 = median_of(list, "rtc16", r.threads) / med;
            std::cout << "  " << pad(r.name, 30, true) << pad(std::to_string(r.threads), 4) << pad(approx(med, 2), 11)
                      << pad(fixed(count / (med * 1e3), 2), 10) << pad(approx(x16, 2), 9) << "\n";
            json << (first_row ? "" : ",") << "\n      {\"rays\": \"" << kind << "\", \"name\": \"" << r.name
                 << "\", \"family\": \"" << r.family << "\", \"threads\": " << r.threads << ", \"median_ms\": " << med
                 << ", \"ratio_to_rtc16\": " << x16 << "}";
            first_row = false;
        }
    };
    print_rows(rows, "camera", rays);
    print_rows(shadow_rows, "shadow", static_cast<double>(hits));
    const Agreement a1 = compare(mine, theirs1), a16 = compare(mine, theirs16);
    const Agreement s1 = compare(blocked_by[0], blocked1), s16 = compare(blocked_by[0], blocked16);
    // Ours must give the same answers on every row: in packets as one ray at a time
    // (mesh_packets.hpp), and on 2 threads as on 1. Any difference is a bug, and the bench says
    // so and fails.
    auto differ = [](const Agreement& a) {
        return a.hit_or_miss || a.other_triangle || a.largest_t_difference > 0.0 || a.blocked_differently;
    };
    for (std::size_t k = 0; k < threads; ++k)
        if (differ(compare(mine, ours_by[k])) || differ(compare(mine, packets_by[k])) ||
            differ(compare(blocked_by[0], blocked_by[k])) || differ(compare(blocked_by[0], blocked_packets_by[k])))
            throw std::logic_error(m.name + ": our answers differ between rows");
    std::cout << "  ours: the same answers in packets as one ray at a time, and on " << max_threads
              << (max_threads == 1 ? " thread" : " threads as on 1") << ", every ray\n";
    // The comparison in one line: our time over Embree's at the same thread count (above 1:
    // Embree is faster), packets against 16-ray packets, one ray against one ray, and the builds.
    std::cout << "  ours over Embree's time:";
    for (int t = 1; t <= max_threads; ++t)
        std::cout << (t > 1 ? ";" : "") << " " << t << (t == 1 ? " thread" : " threads") << ": camera rays "
                  << approx(median_of(rows, "packets", t) / median_of(rows, "rtc16", t), 2) << " (packets), "
                  << approx(median_of(rows, "ours", t) / median_of(rows, "rtc1", t), 2) << " (one ray), shadow rays "
                  << approx(median_of(shadow_rows, "packets", t) / median_of(shadow_rows, "rtc16", t), 2) << " and "
                  << approx(median_of(shadow_rows, "ours", t) / median_of(shadow_rows, "rtc1", t), 2);
    std::cout << "; build (1 thread) " << approx(median_of(builds, "ours", 1) / embree1, 2) << "\n";
    std::cout << "  Embree against ours: rtcIntersect16 " << a16.hit_or_miss << " hit where the other missed, "
              << a16.other_triangle << " another triangle (a shared edge), t within "
              << fixed(a16.largest_t_difference * 1e6, 3) << "e-6 of ours; rtcIntersect1 " << a1.hit_or_miss << " and "
              << a1.other_triangle << "; shadow rays blocked differently: " << s16.blocked_differently << " (16), "
              << s1.blocked_differently << " (1)\n";
    json << "\n      ], \"embree16_hit_or_miss\": " << a16.hit_or_miss << ", \"embree16_other_triangle\": "
         << a16.other_triangle << ", \"embree16_t_difference\": " << a16.largest_t_difference
         << ", \"embree1_hit_or_miss\": " << a1.hit_or_miss << ", \"embree16_blocked_differently\": "
         << s16.blocked_differently << "}";
}

int run(int argc, char** argv)
{
    BenchOptions o;
    if (!parse(argc, argv, o)) return 0;
    std::vector<std::string> names = split(o.meshes);
    if (names.empty()) throw UsageError("--meshes: no mesh named");
    for (const std::string& name : names) {  // every name checked before any work
        int n = 0;
        kind_of(name, n);
    }
    const Camera camera{.width = o.options.width, .height = o.options.height};
    const int max_threads = std::min(2, fast::Workers::cpus());
    std::cout << "mesh_bench: " << camera.width << "x" << camera.height << ", " << o.rounds
              << (o.quick ? " round, no warm-up" : " interleaved rounds after a warm-up") << ", threads pinned\n";
    std::ostringstream json;
    json << "{\n  \"program\": \"mesh_bench\",\n  \"width\": " << camera.width << ",\n  \"height\": " << camera.height
         << ",\n  \"rounds\": " << o.rounds << ",\n  \"meshes\": [";
    for (std::size_t i = 0; i < names.size(); ++i) bench_mesh(mesh_named(names[i]), camera, o, max_threads, json, i == 0);
    json << "\n  ]";
    print_crossover(Camera{.width = std::min(camera.width, 160), .height = std::min(camera.height, 120)}, o.rounds, json);
    const double peak_mb = fast::peak_rss_mb();
    std::cout << "\npeak resident memory of the whole run: ~ " << fixed(peak_mb, 1) << " MB\n";
    json << ",\n  \"peak_rss_mb\": " << peak_mb << "\n}\n";
    if (!o.options.json.empty()) write_file_atomically(o.options.json, json.str());
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program("mesh_bench", [&] { return run(argc, argv); });
}
