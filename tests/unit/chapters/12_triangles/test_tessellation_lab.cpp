// Chapter 12's tessellation lab (tessellation_lab.hpp), small: at 80x60, levels 0 to 4. The
// error over the sphere falls level by level, level 0 differs from the sphere in most of its
// pixels, the exact sphere against itself is off by nothing, and the mesh, its corners on the
// sphere, never covers a pixel the sphere does not.
#include <doctest/doctest.h>

#include <cstdint>
#include <string>

#include "chapters/12_triangles/tessellation_lab.hpp"

using namespace raystep;

namespace {

Camera small_camera()
{
    Camera camera;
    camera.width = 80;
    camera.height = 60;
    return camera;
}

TessellationLab small_lab()
{
    Progress quiet("test", "scene", 6, nullptr);
    return run_tessellation_lab(small_camera(), 0, 4, 1, quiet);
}

}  // namespace

TEST_CASE("tessellation lab: the error over the sphere falls from level 0 to level 4")
{
    const TessellationLab lab = small_lab();
    REQUIRE(lab.rows.size() == 5);
    for (std::size_t i = 0; i < lab.rows.size(); ++i) {
        CHECK(lab.rows[i].level == int(i));
        CHECK(lab.rows[i].triangles == 20 << (2 * i));  // 20 * 4^level, none too thin to keep
        if (i > 0) {
            CHECK(lab.rows[i].error.sphere.rmse < lab.rows[i - 1].error.sphere.rmse);
            CHECK(lab.rows[i].error.all.rmse < lab.rows[i - 1].error.all.rmse);
        }
    }
    // Not just falling: four levels take off well over half of level 1's error (the facets'
    // tilt halves with each level).
    CHECK(lab.rows[4].error.sphere.rmse * 4.0 < lab.rows[1].error.sphere.rmse);
    // The sphere's pixels are a small part of the image, so its error is the larger figure.
    CHECK(lab.rows[4].error.sphere.rmse > lab.rows[4].error.all.rmse);
}

TEST_CASE("tessellation lab: level 0 differs from the sphere in most of its pixels")
{
    const TessellationLab lab = small_lab();
    std::uint64_t sphere = 0;
    for (const bool on : lab.exact.on_sphere) sphere += on ? 1 : 0;
    REQUIRE(sphere > 300);  // the sphere fills a good part of the 4,800 pixels
    const SphereError& e = lab.rows[0].error;
    CHECK(e.differing > sphere / 2);
    CHECK(e.off <= e.differing);
    CHECK(e.largest > 100);  // the outline: sphere against ground or sky
    CHECK(e.sphere.rmse > 20.0);
}

TEST_CASE("tessellation lab: the exact sphere against itself, and drawn again, is off by nothing")
{
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    const LabRender exact = render_lab_scene(exact_scene(), camera, table, 1);
    const LabRender again = render_lab_scene(exact_scene(), camera, table, 1);
    for (const LabRender* other : {&exact, &again}) {
        const SphereError e = error_against(*other, exact);
        CHECK(e.differing == 0);
        CHECK(e.off == 0);
        CHECK(e.largest == 0);
        CHECK(e.all.rmse == 0.0);
        CHECK(e.sphere.rmse == 0.0);
        CHECK(e.sphere.pixels > 300);
    }
}

TEST_CASE("tessellation lab: the mesh lies inside the sphere, so its outline does too")
{
    const Camera camera = small_camera();
    const DirectionTable table(camera);
    const LabRender exact = render_lab_scene(exact_scene(), camera, table, 1);
    for (const int level : {0, 2}) {
        const LabRender mesh = render_lab_scene(tessellation_scene(level), camera, table, 1);
        int mesh_only = 0, sphere_only = 0;
        for (std::size_t i = 0; i < exact.on_sphere.size(); ++i) {
            mesh_only += mesh.on_sphere[i] && !exact.on_sphere[i];
            sphere_only += exact.on_sphere[i] && !mesh.on_sphere[i];
        }
        CHECK(mesh_only == 0);
        CHECK(sphere_only > 0);  // the chords cut the outline short
    }
}

TEST_CASE(
    "tessellation lab: the verdict is the first level under the threshold, and the rows are keyed")
{
    TessellationLab lab{LabRender{Image(1, 1), {}}, {}};
    lab.exact.render_ms = 10.0;
    for (const double rmse : {5.0, 1.0, 0.9, 0.5}) {
        TessellationRow row;
        row.level = static_cast<int>(lab.rows.size());
        row.render_ms = 20.0;
        row.error.sphere.rmse = rmse;
        lab.rows.push_back(row);
    }
    const TessellationRow* good = first_good_level(lab);
    REQUIRE(good != nullptr);
    CHECK(good->level == 2);  // 1.0 is not under 1
    CHECK(first_good_level(lab, 0.1) == nullptr);
    Report report("test");
    report_tessellation(report, lab);
    const std::string json = report.json();
    for (const char* key :
         {"\"tess_exact_render_ms\"", "\"tess_L3_sphere_rmse\"", "\"tess_L0_rmse\"",
          "\"tess_L2_differing\"", "\"tess_verdict_level\": 2", "\"tess_verdict_over_exact\": 2"})
        CHECK_MESSAGE(json.find(key) != std::string::npos, key);
}
