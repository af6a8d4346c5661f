// The scene file's reader and writer (common/scene/scene_file.cpp, scene_writer.cpp) and the
// reading of its bytes (common/scene/scene_input.cpp): the defaults docs/scene-files.md
// states, numbers read to the float a C++ literal gives, a scene written and read back
// unchanged, and a file that is a folder, a pipe or endless refused in one line.
#include <doctest/doctest.h>

#include <sys/stat.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "chapters/07_reflections/scenes.hpp"
#include "common/scene/scene_files.hpp"
#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;

namespace {

std::string refusal_of_path(const std::string& path)
{
    try {
        read_scene_bytes(path);
    } catch (const SettingError& e) {
        return e.what();
    }
    return "read";
}

bool same_material(const Material& a, const Material& b)
{
    return a.colour == b.colour && a.ambient == b.ambient && a.diffuse == b.diffuse && a.specular == b.specular &&
           a.shininess == b.shininess && a.reflectivity == b.reflectivity && a.transparency == b.transparency &&
           a.refractive_index == b.refractive_index && a.absorption == b.absorption;
}

}  // namespace

TEST_CASE("scene file: what a key left out is, as docs/scene-files.md says")
{
    const SceneFile file = read_scene_text(
        R"({"materials": {"plain": {}}, "objects": [{"shape": "sphere", "centre": [1, 2, 3], "radius": 4, "material": "plain"}]})");
    CHECK(file.name.empty());
    CHECK_FALSE(file.max_depth);
    CHECK_FALSE(file.camera_keys);
    CHECK(file.scene.lights.empty());
    CHECK(file.scene.background == Scene{}.background);
    CHECK(same_material(file.scene.objects.at(0).material, Material{}));
    CHECK_FALSE(has_pattern(file.scene.objects[0].checker));
    const Camera seed;
    CHECK(file.camera.eye == seed.eye);
    CHECK(file.camera.turn == seed.turn);
    CHECK(file.camera.focal_640 == seed.focal_640);
    const PointLight light = read_scene_text(R"({"lights": [{"position": [0, 0, 0]}], "objects": []})").scene.lights.at(0);
    CHECK(light.intensity == PointLight{}.intensity);
}

TEST_CASE("scene file: a number reads to the float its digits name, in one rounding")
{
    // 0.1 and 1e-39 (a subnormal) as a C++ literal gives them; 16777217 is not a float and
    // rounds to 16777216 as the literal does.
    const SceneFile file = read_scene_text(
        R"({"background": [0.1, 1e-39, 16777217], "objects": []})");
    CHECK(file.scene.background.x == 0.1f);
    CHECK(file.scene.background.y == 1e-39f);
    CHECK(file.scene.background.z == 16777217.0f);
}

TEST_CASE("scene file: the gallery written and read back is the same scene, bit for bit")
{
    const Scene gallery = gallery_scene();
    const SceneFile written = scene_file_of(gallery, "gallery", 4);
    const SceneFile read = read_scene_text(scene_file_text(written));
    CHECK(read.name == "gallery");
    CHECK(read.max_depth == 4);
    REQUIRE(read.scene.objects.size() == gallery.objects.size());
    for (std::size_t i = 0; i < gallery.objects.size(); ++i) {
        CAPTURE(i);
        CHECK(same_material(read.scene.objects[i].material, gallery.objects[i].material));
        CHECK(read.scene.objects[i].shape.index() == gallery.objects[i].shape.index());
        if (const Sphere* s = std::get_if<Sphere>(&gallery.objects[i].shape)) {
            CHECK(std::get<Sphere>(read.scene.objects[i].shape).centre == s->centre);
            CHECK(std::get<Sphere>(read.scene.objects[i].shape).radius == s->radius);
        }
    }
    CHECK(scene_file_text(read) == scene_file_text(written));  // and its text is a fixed point
}

TEST_CASE("scene file: a tilted plane's normal is normalized once, and reads back as it is written")
{
    // 0.70710677 is float's normalize of (1, -1, 0); normalized again it would move to
    // 0.7071068, and a written scene read back would not be the one written.
    const auto plane_read = [](const std::string& normal) {
        const SceneFile file = read_scene_text(R"({"materials": {"m": {}}, "objects": [{"shape": "plane", "point": [0, 0, 0], "normal": )" +
                                               normal + R"(, "material": "m"}]})");
        return std::get<Plane>(file.scene.objects.at(0).shape);
    };
    const Plane unit = plane_read("[0.70710677, -0.70710677, 0]");
    CHECK(unit.normal == vec3(0.70710677f, -0.70710677f, 0.0f));
    const Plane scaled = plane_read("[3, -3, 0]");  // any length: normalized as it is read
    CHECK(scaled.normal == glm::normalize(vec3(3.0f, -3.0f, 0.0f)));
    Scene tilted;
    tilted.add(scaled, Material{});
    const SceneFile file = read_scene_text(scene_file_text(scene_file_of(tilted, "tilted", 1)));
    CHECK(std::get<Plane>(file.scene.objects.at(0).shape).normal == scaled.normal);
}

TEST_CASE("scene file: the camera's keys give looking_at's camera, and the seed's when they say the seed's")
{
    const SceneFile seed_like = read_scene_text(
        R"({"camera": {"eye": [0, 0, -600], "look_at": [0, 0, 0], "up": [0, -1, 0]}, "objects": []})");
    CHECK(seed_like.camera.turn == Camera{}.turn);
    CHECK(seed_like.camera.focal_640 == Camera{}.focal_640);
    const SceneFile wide = read_scene_text(R"({"camera": {"fov": 90}, "objects": []})");
    CHECK(wide.camera.focal_640 == doctest::Approx(320.0f));  // half of 640 wide over tan(45 degrees)
}

TEST_CASE("scene file: its bytes, with a folder, a pipe, a missing file and an endless one refused")
{
    const auto dir = scratch::fresh_folder("scene-bytes");
    const std::string file = (dir / "a.json").string();
    std::ofstream(file) << "{\"objects\": []}";
    CHECK(read_scene_bytes(file) == "{\"objects\": []}");
    CHECK(refusal_of_path(dir.string()) == "cannot read scene file '" + dir.string() + "': it is a folder, not a file");
    const std::string fifo = (dir / "pipe").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(refusal_of_path(fifo) == "cannot read scene file '" + fifo + "': it is a pipe, not a file");  // no wait
    CHECK(refusal_of_path((dir / "none.json").string()) ==
          "cannot read scene file '" + (dir / "none.json").string() + "': " + std::strerror(ENOENT));
    CHECK(refusal_of_path("/dev/zero") == "/dev/zero: larger than 16 MiB, the most a scene file may be");
    CHECK(refusal_of_path("a\x1b[2Jb") == "cannot read scene file 'a\\x1b[2Jb': " + std::string(std::strerror(ENOENT)));
    std::filesystem::remove_all(dir);
}

TEST_CASE("scene file: the chapter's number comes from its program's name")
{
    CHECK(chapter_number("07_reflections") == 7);
    CHECK(chapter_number("10_fast") == 10);
    CHECK(chapter_number("live") == 0);
}

TEST_CASE("scene file: the complete file docs/scene-files.md shows is scenes/gallery.json as it is")
{
    const std::string root = RAYSTEP_SOURCE_DIR;
    const std::string page = scratch::read(root + "/docs/scene-files.md");
    const std::string marker = "<!-- example: scenes/gallery.json -->\n```json\n";
    const std::size_t start = page.find(marker);
    REQUIRE(start != std::string::npos);
    const std::size_t from = start + marker.size();
    const std::size_t end = page.find("```\n", from);
    REQUIRE(end != std::string::npos);
    CHECK(page.substr(from, end - from) == scratch::read(root + "/scenes/gallery.json"));
}
