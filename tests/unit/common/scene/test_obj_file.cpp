// The OBJ reader (common/scene/obj_file.cpp) on real files, the ones Debian's package
// assimp-testmodels installs in /usr/share/assimp/models/OBJ (models, and files made to break
// readers), each with its outcome pinned; and on tiny files written here: a quad's fan and
// winding, relative indices, normals made unit length, materials, and placed_in_box.
// The bad files are in test_obj_file_errors.cpp.
#include <doctest/doctest.h>

#include <charconv>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "tests/unit/support/obj_files.hpp"
#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace obj_test;

namespace {

const fs::path kAssimpObj = "/usr/share/assimp/models/OBJ";

// A file's outcome: it loads, with these faces and kept triangles, or it is refused with a
// message that contains `refused`.
struct Outcome {
    std::size_t faces = 0, triangles = 0;
    std::string refused;
};

// Faces counted with grep -c '^f ', triangles as the loader keeps them (a polygon of n corners
// is n - 2 of them, less those of zero area, which count_faces checks below).
const std::map<std::string, Outcome> kOutcomes = {
    {"WusonOBJ.obj", {3732, 3732, ""}},
    {"box.obj", {6, 12, ""}},
    {"box_UTF16BE.obj", {0, 0, "UTF-16 or UTF-32 text (it starts with a byte order mark)"}},
    // Its face of 936 corners goes round the square 1 2 3 4 again and again: fanned, half its
    // triangles have zero area, the rest are the same two triangles, over and over (a warning).
    {"box_longline.obj", {6, 478, ""}},
    {"box_mat_with_spaces.obj", {6, 12, ""}},
    {"box_without_lineending.obj", {6, 12, ""}},
    // One polygon of 66 corners, a ring cut open along an edge used twice: not convex, so its
    // fan covers the hole too (a warning says so).
    {"concave_polygon.obj", {1, 64, ""}},
    {"cube_mtllib_after_g.obj", {12, 12, ""}},  // its mtllib names a .mat that is not there
    {"cube_usemtl.obj", {12, 12, ""}},
    {"cube_with_vertexcolors.obj", {12, 12, ""}},
    {"cube_with_vertexcolors_uni.obj", {12, 12, ""}},
    {"empty_mat.obj", {256, 256, ""}},
    {"multiple_spaces.obj", {1, 1, ""}},
    // "3.1+e2" is 3.1 to tinyobjloader (it stops at the '+'), and maybe 310 to its writer.
    {"number_formats.obj", {0, 0, "line 11: vertex coordinate '3.1+e2' is not a number"}},
    {"point_cloud.obj", {0, 0, "no triangles: no faces, only 3 vertices"}},
    {"regr01.obj", {2710, 2706, ""}},
    {"regr_3429812.obj", {3, 4, ""}},
    {"space_in_material_name.obj", {1, 64, ""}},
    {"spider.obj", {1368, 1312, ""}},
    {"testline.obj",
     {0, 0, "no triangles: no faces, only 6 lines and 0 points, which a ray cannot hit"}},
    {"testmixed.obj", {6, 12, ""}},
    {"testpoints.obj",
     {0, 0, "no triangles: no faces, only 0 lines and 6 points, which a ray cannot hit"}},
};

ObjFile load(const fs::path& path)
{
    try {
        return read_obj_file(path.string());
    } catch (const SceneError& e) {
        FAIL(e.what());
    }
    return {};
}

bool has_warning(const ObjFile& file, const std::string& part)
{
    for (const std::string& w : file.stats.warnings)
        if (w.find(part) != std::string::npos) return true;
    return false;
}

// The name of the material of the first triangle.
std::string first_material(const ObjFile& file)
{
    return file.materials.at(static_cast<std::size_t>(file.mesh.material_of.at(0))).name;
}

}  // namespace

TEST_CASE("obj file: every OBJ of assimp-testmodels loads or is refused in one line, as pinned")
{
    REQUIRE_MESSAGE(fs::is_directory(kAssimpObj), "install the Debian package assimp-testmodels");
    std::size_t seen = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(kAssimpObj)) {
        if (entry.path().extension() != ".obj") continue;
        const std::string name = entry.path().filename().string();
        CAPTURE(name);
        ++seen;
        ObjFile file;
        std::string message;
        try {
            file = read_obj_file(entry.path().string());
        } catch (const SceneError& e) {
            message = e.what();
        }
        // A file that a new version of the package adds: either outcome, but never a crash, a
        // hang or a message of two lines.
        if (message.empty())
            check_mesh(file);
        else
            CHECK_MESSAGE(one_line_naming(message, entry.path().string()), message);
        const auto pinned = kOutcomes.find(name);
        if (pinned == kOutcomes.end()) continue;
        const Outcome& expected = pinned->second;
        if (!expected.refused.empty()) {
            CHECK_MESSAGE(message.find(expected.refused) != std::string::npos, message);
            continue;
        }
        REQUIRE_MESSAGE(message.empty(), message);
        const FaceCount counted = count_faces(entry.path());
        CHECK(file.stats.faces == expected.faces);
        CHECK(file.stats.faces == counted.faces);
        CHECK(file.stats.triangles == expected.triangles);
        CHECK(file.stats.triangles + file.stats.zero_area_dropped == counted.fanned);
    }
    CHECK(seen >= kOutcomes.size());
}

TEST_CASE("obj file: what assimp's files hold comes through: normals, materials, names with spaces")
{
    const ObjFile wuson = load(kAssimpObj / "WusonOBJ.obj");
    CHECK(wuson.mesh.normals.size() == 2076);  // every "vn" line of it is used
    CHECK(wuson.mesh.material_of.empty());
    CHECK(first_material(load(kAssimpObj / "box_mat_with_spaces.obj")) ==
          "Material name with many, many spaces");
    const ObjFile plastic = load(kAssimpObj / "space_in_material_name.obj");
    CHECK(first_material(plastic) == "Hard Shiny Plastic White");
    CHECK(plastic.materials.at(0).material.colour == vec3(0.141176f, 0.184314f, 0.411765f));
    CHECK(plastic.materials.at(0).material.shininess == 400.0f);
    CHECK(has_warning(plastic, "line 77 "));  // its one face is not convex
    const ObjFile lost = load(kAssimpObj / "cube_mtllib_after_g.obj");
    CHECK(has_warning(lost, "cube_mtllib_after_g.mat: cannot read it"));
    CHECK(first_material(lost) == "MyMaterial");
    const ObjFile three = load(kAssimpObj / "cube_usemtl.obj");  // mtl3 is in no .mtl
    CHECK(three.materials.size() == 3);
    CHECK(has_warning(three, "material 'mtl3' is not in a .mtl file read"));
    const ObjFile spider = load(kAssimpObj / "spider.obj");
    CHECK(spider.stats.zero_area_dropped == 56);
    CHECK(spider.mesh.normals.size() == 746);  // its zero normal only on triangles dropped
    const ObjFile mixed = load(kAssimpObj / "testmixed.obj");
    CHECK(mixed.stats.lines_ignored == 6);
    CHECK(mixed.stats.points_ignored == 6);
}

// tinyobjloader computes each number in double its own way (digit by digit, then times 5^e and
// 2^e), not always the double nearest the digits; rounded to float, it still gives the float
// nearest them, here for every coordinate of every file that loads.
TEST_CASE("obj file: every coordinate of assimp's files is the float nearest its digits")
{
    std::size_t compared = 0;
    for (const fs::directory_entry& entry : fs::directory_iterator(kAssimpObj)) {
        if (entry.path().extension() != ".obj" || refusal(entry.path().string()) != "loads")
            continue;
        const ObjFile file = read_obj_file(entry.path().string());
        std::ifstream in(entry.path(), std::ios::binary);
        std::size_t vertex = 0;
        for (std::string line; std::getline(in, line);) {
            std::istringstream words(line);
            std::string word;
            if (!(words >> word) || word != "v") continue;
            for (int axis = 0; axis < 3 && words >> word; ++axis) {
                const char* digits = word.c_str() + (word[0] == '+' ? 1 : 0);
                float nearest = 0.0f;
                std::from_chars(digits, word.c_str() + word.size(), nearest);
                CHECK(file.mesh.vertices.at(vertex)[axis] == nearest);
                ++compared;
            }
            ++vertex;
        }
    }
    CHECK(compared > 15000);
}

TEST_CASE(
    "obj file: a quad is two triangles of its winding, relative indices work, normals are made "
    "unit")
{
    const fs::path dir = scratch::fresh_folder("obj-good");
    const std::string square = "v 0 0 0\nv 2 0 0\nv 2 2 0\nv 0 2 0\n";
    const ObjFile quad = load(write(dir, "quad.obj", square + "vn 0 0 5\nf 1//1 2//1 3//1 4//1\n"));
    check_mesh(quad);
    REQUIRE(quad.mesh.triangles.size() == 2);
    CHECK(quad.mesh.triangles[0] == std::array{0, 1, 2});
    CHECK(quad.mesh.triangles[1] == std::array{0, 2, 3});
    for (std::size_t i = 0; i < 2; ++i)
        CHECK(geometric_normal(triangle_of(quad.mesh, i)) == vec3(0, 0, 1));
    CHECK(quad.mesh.normals == std::vector{vec3(0, 0, 1)});
    CHECK(quad.stats.polygons_split == 1);
    CHECK(quad.stats.polygons_not_convex == 0);

    const ObjFile relative =
        load(write(dir, "relative.obj", square + "f -4 -3 -2 -1\nv 0 0 1\nf -1 -4 -3\n"));
    REQUIRE(relative.mesh.triangles.size() == 3);
    CHECK(relative.mesh.triangles[1] == std::array{0, 2, 3});
    CHECK(relative.mesh.triangles[2] == std::array{4, 1, 2});  // -1 is now the fifth vertex

    const ObjFile tilted =
        load(write(dir, "tilted.obj",
                   "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 3 4 0\nvn 0 0 1e-30\nf 1//1 2//2 3//2\n"));
    CHECK(tilted.mesh.normals == std::vector{vec3(0.6f, 0.8f, 0), vec3(0, 0, 1)});

    const ObjFile partial =
        load(write(dir, "partial.obj", square + "vn 0 0 1\nf 1//1 2//1 3//1\nf 1 3 4\n"));
    CHECK(partial.mesh.normals.empty());
    CHECK(has_warning(partial,
                      "normals left out (the mesh is shaded flat): some face corners have none"));
    const ObjFile zero = load(write(dir, "zero.obj", square + "vn 0 0 0\nf 1//1 2//1 3//1\n"));
    CHECK(zero.mesh.normals.empty());
    CHECK(has_warning(zero, "line 5 ('vn 0 0 0'): zero length"));
    fs::remove_all(dir);
}

TEST_CASE(
    "obj file: triangles of zero area are dropped and counted, a concave face is warned about")
{
    const fs::path dir = scratch::fresh_folder("obj-fans");
    const ObjFile line =
        load(write(dir, "line.obj", "v 0 0 0\nv 1 1 1\nv 2 2 2\nv 0 1 0\nf 1 2 3\nf 1 2 4\n"));
    check_mesh(line);
    CHECK(line.stats.zero_area_dropped == 1);
    CHECK(line.mesh.triangles == std::vector{std::array{0, 1, 3}});
    // An L of six corners, fanned from its inner corner's neighbour: the fan covers the notch.
    const ObjFile ell = load(write(
        dir, "ell.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 3 4 5 6 1 2\n"));
    CHECK(ell.stats.polygons_not_convex == 1);
    CHECK(has_warning(ell, "line 7 ('f 3 4 5 6 1 2'): this face is not convex"));
    // A straight run of corners, as float has them: 0.1, 0.7 and 0.3, 2.1 round to floats
    // that are not quite in proportion, so the turn at the middle one is 1e-8 or so, either way.
    const ObjFile run = load(write(
        dir, "run.obj", "v 0 0 0\nv 0.1 0.7 0\nv 0.3 2.1 0\nv -1 2.1 0\nv -1 0 0\nf 1 2 3 4 5\n"));
    CHECK(run.stats.polygons_not_convex == 0);
    CHECK(run.stats.triangles + run.stats.zero_area_dropped == 3);
    fs::remove_all(dir);
}

TEST_CASE("obj file: materials from the .mtl, clamped into raystep's ranges")
{
    const fs::path dir = scratch::fresh_folder("obj-materials");
    write(dir, "m.mtl",
          "newmtl shiny\nKd 0.5 0.25 1\nKs 0.2 0.4 0.6\nNs 50\nd 0.25\nNi 1.5\n"
          "newmtl wild\nKd 1e999 -1 2\nKs 1e7 1e7 1e7\nNs -5\nTr 1.5\nNi 0\n");
    const ObjFile file =
        load(write(dir, "m.obj",
                   "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl shiny\nf 1 2 3\n"
                   "usemtl  wild \nf 1 2 3\nusemtl nowhere\nf 1 2 3\n"));
    check_mesh(file);
    REQUIRE(file.materials.size() == 4);  // shiny, wild, nowhere, and none for the first face
    const Material& shiny = file.materials[0].material;
    CHECK(shiny.colour == vec3(0.5f, 0.25f, 1.0f));
    CHECK(shiny.diffuse == 1.0f);
    CHECK(shiny.specular == doctest::Approx(0.4f));
    CHECK(shiny.shininess == 50.0f);
    CHECK(shiny.transparency == 0.75f);
    CHECK(shiny.refractive_index == 1.5f);
    const Material& wild = file.materials[1].material;
    CHECK(wild.colour == vec3(Material{}.colour.x, 0.0f, 2.0f));  // infinity: the default
    CHECK(wild.specular == 1e6f);
    CHECK(wild.shininess == 0.0f);
    CHECK(wild.transparency == 1.0f);  // Tr 1.5 is d = -0.5
    CHECK(wild.refractive_index == 1.0f);
    CHECK(file.materials[2].name == "nowhere");
    CHECK(has_warning(file, "material 'nowhere' is not in a .mtl file read"));
    std::vector<std::string> names;
    for (const int m : file.mesh.material_of)
        names.push_back(file.materials[static_cast<std::size_t>(m)].name);
    CHECK(names == std::vector<std::string>{"", "shiny", "wild", "nowhere"});
    const ObjFile unnamed =
        load(write(dir, "unnamed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl \nf 1 2 3\n"));
    CHECK(unnamed.materials.size() == 1);  // no "usemtl" yet, and one without a name: the same
    CHECK(unnamed.mesh.material_of == std::vector{0, 0});
    // The same file by another name is read again (tinyobjloader knows files by name), and
    // counts against the limit.
    ObjLimits one;
    one.max_material_files = 1;
    const ObjFile again =
        read_obj_file(write(dir, "again.obj",
                            "mtllib m.mtl\nmtllib ./m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
                          .string(),
                      one);
    CHECK(again.materials.size() == 2);
    CHECK(has_warning(again, "./m.mtl: one more than the 1 .mtl files an OBJ file may read"));
    fs::remove_all(dir);
}
