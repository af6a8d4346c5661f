// Chapter 12: triangles. A model read from an OBJ file (Debian's assimp-testmodels' Wuson by
// default), an icosphere and the true sphere beside it, on chapter 04's ground, shaded and
// shadowed as in chapter 06 (the model smooth-shaded with its file's normals), every ray
// through a bounding volume hierarchy. The report gives the verdict on the two triangle tests
// first (rays aimed at the shared edges of closed meshes: how many slip through), then the
// terminator and leak pictures' counts, the model, the tree, the render, and the same frame
// in packets of rays (packet_render.hpp). With --tessellation, the tessellation lab follows:
// icospheres of level 0 to 7 against the exact sphere, error against time
// (tessellation_lab.hpp), and --tessellation-plot PATH draws it. With --window, the scene is
// flown in chapter 11's window instead, drawn in packets (live_triangles.hpp).
#include <cstdint>
#include <string>

#include "chapters/12_triangles/leak_lab.hpp"
#include "chapters/12_triangles/boxes_picture.hpp"
#include "chapters/12_triangles/leak_picture.hpp"
#include "chapters/12_triangles/live_triangles.hpp"
#include "chapters/12_triangles/render.hpp"
#include "chapters/12_triangles/render_lab.hpp"
#include "chapters/12_triangles/scene_bvh.hpp"
#include "chapters/12_triangles/terminator_lab.hpp"
#include "chapters/12_triangles/tessellation_lab.hpp"
#include "chapters/12_triangles/tessellation_plot_lab.hpp"
#include "chapters/12_triangles/triangle_scene.hpp"
#include "common/scene/obj_file.hpp"
#include "common/shell/cli.hpp"
#include "common/shell/program.hpp"
#include "common/shell/progress.hpp"
#include "common/shell/publish.hpp"
#include "common/shell/report.hpp"

#ifdef RAYSTEP_HAVE_WINDOW  // SDL2 was found (chapters/12_triangles/CMakeLists.txt)
#include "chapters/11_live/app/window.hpp"
#endif

using namespace raystep;

namespace {

const std::string kDefaultModel = "/usr/share/assimp/models/OBJ/WusonOBJ.obj";
constexpr double kModelYaw = 2.4;  // radians: Wuson three-quarters toward the eye

// "55 leaks, 1 double hit": a tally in words.
std::string leaks_and_double_hits(int leaks, int double_hits)
{
    return std::to_string(leaks) + (leaks == 1 ? " leak, " : " leaks, ") + std::to_string(double_hits) +
           (double_hits == 1 ? " double hit" : " double hits");
}

// The verdict: on closed meshes, rays aimed at every corner and along every edge, from inside
// and outside; each test's leaks and double hits.
void report_leaks(Report& report)
{
    report.heading("rays aimed at the shared edges and corners of closed meshes");
    struct Case {
        const char* key;
        const char* name;
        Mesh mesh;
        dvec3 centre;
        double size;
    };
    const dvec3 far(1e6, -1e6, 1e6);
    const Case cases[] = {{"ico1", "icosphere 1", icosphere(1), dvec3(0.0), 1.0},
                          {"ico2", "icosphere 2", icosphere(2), dvec3(0.0), 1.0},
                          {"cube", "cube", cube(), dvec3(0.0), 1.0},
                          {"ico2_far", "icosphere 2 at 1e6", icosphere(2, far, 100.0), far, 100.0}};
    std::uint64_t seed = 1;
    for (const Case& c : cases) {
        const MeshLeaks leaks = tally_leaks(c.mesh, c.centre, c.size, seed++);
        const std::string tag = std::string(c.name) + ": ";
        report.count(std::string(c.key) + "_rays", tag + "rays", static_cast<std::uint64_t>(leaks.rays()));
        for (const TriangleMethod m : kTriangleMethods) {
            const std::string key = std::string(c.key) + (m == TriangleMethod::watertight ? "_wt" : "_mt");
            report.text(key, tag + method_name(m), leaks_and_double_hits(leaks.leaks(m), leaks.double_hits(m)));
        }
    }
    // And what each costs: the same kind of rays (from near the centre of an icosphere of level
    // 2 to its edges and corners), every triangle tested.
    for (const TriangleMethod m : kTriangleMethods) {
        int hits = 0;
        const double ns = ns_per_test(m, icosphere(2), vec3(0.01f, -0.02f, 0.03f), 7, hits);
        const std::string key = m == TriangleMethod::watertight ? "wt" : "mt";
        report.count(key + "_timed_hits", std::string(method_name(m)) + ": hits among the timed tests",
                     static_cast<std::uint64_t>(hits));
        report.measured(key + "_ns", std::string(method_name(m)) + ": time per test", ns, "ns");
    }
}

// The tessellation lab (--tessellation): its rows after all the others, and its figure when
// --tessellation-plot asks for it. Seconds of work, so a progress line on a terminal.
void add_tessellation_lab(Report& report, const Camera& camera, const Options& options, const std::string& plot,
                          std::vector<ExtraFile>& extras)
{
    const int first = 0, last = kTessellationLastLevel;
    Progress progress(RAYSTEP_CHAPTER, "tessellation lab: scene", tessellation_scenes(first, last), options.quiet);
    const TessellationLab lab = run_tessellation_lab(camera, first, last, options.frames, progress);
    progress.clear();
    report_tessellation(report, lab);
    if (!plot.empty()) extras.push_back({plot, tessellation_svg(tessellation_curve(lab))});
}

struct Model {
    Mesh mesh;
    std::string line;  // for the report: what was read
    double load_ms = 0.0;
};

Model read_model(const std::string& path)
{
    ObjFile file;
    try {
        file = read_obj_file(path);
    } catch (const SceneError& e) {
        throw UsageError(e.what());  // it names the file, and the line
    }
    Model model{turned_upright(file.mesh, kModelYaw), {}, file.stats.load_seconds * 1e3};
    model.line = std::to_string(file.stats.faces) + " faces, " + std::to_string(file.stats.triangles) +
                 " triangles, " + std::to_string(file.stats.vertices) + " vertices";
    return model;
}

// The scene with the model placed in it, checked. A file the command line names is the user's
// input: what is wrong with it (SceneError, which elsewhere means a bug in a built-in scene)
// is one line and exit status 2, as for a scene file.
Scene scene_around(const Model& model, const std::string& path, CornerNormals& normals)
{
    try {
        Scene scene = triangle_scene(model.mesh, &normals);
        validate(scene);
        return scene;
    } catch (const SceneError& e) {
        throw UsageError(printable(path) + ": " + e.what());
    }
}

// --window's choices: chapter 11's.
struct WindowChoices {
    bool window = false;
    std::string events;  // the script's path
    std::string shots = ".";
    int passes = 64;
};

// The scene flown in chapter 11's window, drawn in packets; on quit, the window's report.
int run_window(Options& options, const WindowChoices& w, const std::string& model_path)
{
#ifdef RAYSTEP_HAVE_WINDOW
    live::check_shot_folder(w.shots);
    live::WindowSetup setup;
    if (!w.events.empty()) setup.events = live::read_events(w.events);
    check_outputs(options, {.image = false});
    const Model model = read_model(model_path);
    auto normals = std::make_shared<CornerNormals>();
    const Scene scene = scene_around(model, model_path, *normals);
    setup.width = options.width;
    setup.height = options.height;
    setup.menu = triangle_menu(scene, normals);
    setup.scene_files = false;
    setup.passes = w.passes;
    setup.shots = w.shots;
    setup.quiet = options.quiet;
    const live::WindowResult r = live::run_window(setup);
    if (r.signal != 0) {  // killed: no report, no JSON
        live::die_of(r.signal);
        return 128 + r.signal;
    }
    // The frames drawn depend on when the quit came: "~", as the times.
    Report report = start_report(RAYSTEP_CHAPTER, "the window, the scene drawn in packets", options);
    report.text("", "frames rendered", "~ " + Report::grouped(static_cast<std::uint64_t>(r.frames)));
    report.json_only("frames", r.frames);
    report.measured("median_ms", "render time, median", r.timing.median_ms, "ms");
    report.measured("fps", "frames per second, median", 1000.0 / r.timing.median_ms, "");
    report.count("screenshots", "screenshots written", static_cast<std::uint64_t>(r.screenshots));
    publish_report(options, report);
    return r.failed_screenshots > 0 ? 1 : 0;  // each failure was told on stderr as it came
#else
    (void)options, (void)w, (void)model_path;
    throw UsageError("--window: this build has no window (SDL2 was not found: apt-get install libsdl2-dev)");
#endif
}

int run(int argc, char** argv)
{
    CommandLine cli(RAYSTEP_CHAPTER,
                    "Draws a model from an OBJ file (smooth-shaded when the file has normals), an "
                    "icosphere and a sphere on the ground, through a bounding volume hierarchy; also "
                    "writes NAME-leaks.png (the rays one triangle test lets through a closed mesh), "
                    "NAME-terminator.png (the shadow terminator of smooth shading, and its remedy) and "
                    "NAME-boxes.png (the tree's boxes each camera ray tests).");
    Options options;
    std::string model_path = kDefaultModel;
    cli.add_string("--model", &model_path, "PATH", "the OBJ file to draw (default: " + kDefaultModel + ")");
    bool tessellation = false;
    std::string tessellation_plot;
    cli.add_switch("--tessellation", &tessellation,
                   "also draw a sphere exactly and as icospheres of level 0 to " +
                       std::to_string(kTessellationLastLevel) +
                       " (--frames runs each) and report error against time");
    cli.add_output("--tessellation-plot", &tessellation_plot,
                   "also write the tessellation lab's error against time as an SVG (needs --tessellation)");
    WindowChoices w;
    cli.add_switch("--window", &w.window,
                   "fly the scene in chapter 11's window (its keys), drawn in packets; no image, no labs");
    cli.add_string("--events", &w.events, "FILE", "the window's event script, as chapter 11's (needs --window)");
    cli.add_string("--shots", &w.shots, "DIR", "the window's screenshot folder (default: here)");
    cli.add_int("--passes", &w.passes, 1, 256, "frames a still view averages in the window (default 64)");
    if (!cli.parse(argc, argv, options)) return 0;
    if (!tessellation_plot.empty() && !tessellation)
        throw UsageError("--tessellation-plot: needs --tessellation (the lab it draws)");
    if (w.window) cli.refuse_in_mode("--window", {"--out", "--frames", "--tessellation", "--tessellation-plot"});
    for (const char* flag : {"--events", "--shots", "--passes"})
        if (!w.window && cli.given(flag)) throw UsageError(std::string(flag) + ": needs --window");
    if (w.window) return run_window(options, w, model_path);
    check_outputs(options, {.beside = {"leaks.png", "terminator.png", "boxes.png"}});

    const Model model = read_model(model_path);
    CornerNormals normals;  // the model's, if its file has them: smooth shading
    const Scene scene = scene_around(model, model_path, normals);
    Camera camera;  // the seed's: at (0, 0, -600), looking down +z
    camera.width = options.width;
    camera.height = options.height;
    const DirectionTable table(camera);

    const Stopwatch build;
    const SceneBvh bvh(scene);
    const double build_ms = build.elapsed_ms();

    Image image(camera.width, camera.height);
    Counters counters;
    TreeCounters tree;
    Progress progress(RAYSTEP_CHAPTER, "frame", static_cast<std::uint64_t>(options.frames), options.quiet);
    progress.phase("the image", "frame", static_cast<std::uint64_t>(options.frames));
    const Timing timing = time_runs(options.frames, [&] {
        counters = Counters{};
        tree = TreeCounters{};
        render_with_bvh(scene, bvh, camera, table, image, counters, tree, &normals);
        progress.advance();
    });
    progress.phase("the labs", "step", 4);

    Report report = start_report(RAYSTEP_CHAPTER,
                                 std::to_string(count_of<Triangle>(scene)) + " triangles, " +
                                     std::to_string(count_of<Sphere>(scene)) + " sphere, " +
                                     std::to_string(count_of<Plane>(scene)) + " plane, shadows, a BVH",
                                 options);
    report_leaks(report);
    progress.advance();
    Image terminator_image(camera.width, camera.height);
    report_terminator(report, draw_terminator_picture(camera, terminator_image));
    progress.advance();
    Image leak_image(camera.width, camera.height);
    const LeakPicture picture = draw_leak_picture(camera, leak_image);
    report.heading("the leak picture: rays from the eye along the edges of an icosphere of level " +
                   std::to_string(kLeakPictureLevel));
    report.count("picture_rays", "rays", static_cast<std::uint64_t>(picture.rays));
    for (const TriangleMethod m : kTriangleMethods) {
        const int i = static_cast<int>(m);
        report.text(std::string("picture_") + (i ? "wt" : "mt"), method_name(m),
                    leaks_and_double_hits(picture.leaks[i], picture.double_hits[i]));
    }
    progress.advance();
    report.heading("the model");
    report.text("model", "file", printable(model_path));
    report.text("model_size", "read", model.line);
    report.measured("model_load_ms", "read in", model.load_ms, "ms");
    report.heading("the tree");
    const triangles::BvhStats stats = triangles::statistics(bvh.tree());
    report.count("bvh_nodes", "nodes", static_cast<std::uint64_t>(stats.nodes));
    report.count("bvh_leaves", "leaves", static_cast<std::uint64_t>(stats.leaves));
    report.count("bvh_depth", "deepest leaf", static_cast<std::uint64_t>(stats.max_depth));
    report.count("bvh_bytes", "memory, bytes", static_cast<std::uint64_t>(stats.bytes));
    report.number("bvh_sah", "SAH cost (tests per ray through the root)", stats.sah_cost, "", 4);
    report.measured("bvh_build_ms", "built in", build_ms, "ms");
    report.heading("the render");
    counters.add_to(report);
    const std::uint64_t rays = counters.primary_rays + counters.shadow_rays;
    report.number("nodes_per_ray", "boxes tested per ray", rays ? double(tree.nodes_visited) / double(rays) : 0.0, "", 4);
    report.number("tests_per_ray", "objects tested per ray",
                  rays ? double(counters.intersection_tests) / double(rays) : 0.0, "", 4);
    Image boxes_image(camera.width, camera.height);
    report_boxes_picture(report, draw_boxes_picture(bvh, camera, table, boxes_image));
    report_render_time(report, timing);
    report_packets(report, scene, camera, normals, image, counters, timing, options.frames);
    report_loop_against_tree(report, scene, bvh);
    progress.clear();
    std::vector<ExtraFile> extras{extra_png(options.out, "leaks", leak_image),
                                  extra_png(options.out, "terminator", terminator_image),
                                  extra_png(options.out, "boxes", boxes_image)};
    if (tessellation) add_tessellation_lab(report, camera, options, tessellation_plot, extras);
    publish(options, image, report, extras);
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    return run_program(RAYSTEP_CHAPTER, [&] { return run(argc, argv); });
}
