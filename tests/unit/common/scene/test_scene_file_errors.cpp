// The scene file's reader (common/scene/scene_file.cpp) on malformed files: each is refused
// with one line that says where (line and column), which key (its path) and what was
// expected, as a SettingError, the error the programs turn into exit code 2. The program
// rows of tests/programs/bad_scene_files.txt try a few of these through 05_shading.
#include <doctest/doctest.h>

#include <string>

#include "common/scene/scene_files.hpp"

using namespace raystep;

namespace {

// The reader's message for `text`, or "accepted".
std::string refusal(const std::string& text)
{
    try {
        read_scene_text(text);
    } catch (const SettingError& e) {
        return e.what();
    }
    return "accepted";
}

// One red material and `objects`, each line of the file as written here.
std::string with_red(const std::string& objects)
{
    return "{\n  \"materials\": {\"red\": {\"colour\": [0.8, 0.1, 0.1]}},\n  \"objects\": [\n" + objects +
           "\n  ]\n}\n";
}

const std::string kSphereAt = R"(    {"shape": "sphere", "centre": )";

}  // namespace

TEST_CASE("scene file errors: the syntax, with its line and column")
{
    CHECK(refusal("") == "line 1, column 1: syntax error while parsing value: unexpected end of input, "
                         "expected a value: an object, a list, a string, a number, true, false or null");
    CHECK(refusal(with_red(kSphereAt + R"([0, 0, 0], "radius": 100, "material": "red"},)")) ==
          "line 5, column 3: syntax error while parsing value: unexpected ']', "
          "expected a value: an object, a list, a string, a number, true, false or null");
    CHECK(refusal("{\n  // a red ball\n  \"objects\": []\n}\n") ==
          "line 2, column 3: syntax error while parsing object key: invalid literal, last read: '{<U+000A>  /', "
          "expected string literal (JSON has no comments)");
    CHECK(refusal("{\n  \"name\": \"caf\xe9\",\n  \"objects\": []\n}\n") ==
          "line 2, column 16: syntax error while parsing value: invalid string: ill-formed UTF-8 byte, "
          "last read: '\"caf\\xe9\"'");
    CHECK(refusal(with_red(kSphereAt + R"([0, NaN, 0], "radius": 100, "material": "red"})")) ==
          "line 4, column 39: syntax error while parsing value: invalid literal, last read: '0, N' "
          "(JSON has no NaN or infinity)");
    CHECK(refusal(with_red(kSphereAt + R"([0, 0, 0], "radius": 1e999, "material": "red"})")) ==
          "line 4, column 60: syntax error: number overflow parsing '1e999'");
}

TEST_CASE("scene file errors: a column counts characters, not bytes")
{
    // "é" is two bytes of UTF-8 and one column, as an editor shows it.
    CHECK(refusal("{\"name\": \"\xc3\xa9\", \"objects\": [], x}") ==
          "line 1, column 30: syntax error while parsing object key: invalid literal, "
          "last read: '\"objects\": [], x', expected string literal");
}

TEST_CASE("scene file errors: a wrong type names the key's path")
{
    CHECK(refusal("[\n  {\"shape\": \"sphere\", \"centre\": [0, 0, 0], \"radius\": 100}\n]\n") ==
          "line 1, column 1: the file: expected an object {...}, got a list [...]");
    CHECK(refusal(with_red(kSphereAt + R"("the middle", "radius": 100, "material": "red"})")) ==
          "line 4, column 35: objects[0].centre: expected a list of three numbers [x, y, z], got a string");
    CHECK(refusal(with_red(kSphereAt + R"([0, 0], "radius": 100, "material": "red"})")) ==
          "line 4, column 35: objects[0].centre: expected a list of three numbers [x, y, z], got a list of 2");
    CHECK(refusal("{\n  \"max_depth\": 2.5,\n  \"objects\": []\n}\n") ==
          "line 2, column 16: max_depth: expected a whole number, got 2.5");
    CHECK(refusal(R"({"objects": [], "materials": []})") ==
          "line 1, column 30: materials: expected an object {\"name\": {...}, ...}, got a list [...]");
}

TEST_CASE("scene file errors: a missing key, and an unknown one with the nearest known key")
{
    CHECK(refusal(with_red(kSphereAt + R"([0, 0, 0], "material": "red"})")) ==
          "line 4, column 5: objects[0]: missing key 'radius'");
    CHECK(refusal("{\n  \"materials\": {\"red\": {\"colour\": [0.8, 0.1, 0.1]}}\n}\n") ==
          "line 1, column 1: the file: missing key 'objects'");
    CHECK(refusal(with_red(kSphereAt + R"([0, 0, 0], "radus": 100, "material": "red"})")) ==
          "line 4, column 46: objects[0].radus: unknown key, did you mean 'radius'? "
          "(expected one of shape, material, checker, centre, radius)");
    CHECK(refusal("{\n  \"materials\": {\"red\": {\"color\": [0.8, 0.1, 0.1]}},\n  \"objects\": []\n}\n") ==
          "line 2, column 25: materials.red.color: unknown key, did you mean 'colour'? (expected one of colour, "
          "absorption, ambient, diffuse, specular, shininess, reflectivity, transparency, refractive_index)");
    CHECK(refusal(R"({"objects": [], "lihgts": []})") ==
          "line 1, column 17: lihgts: unknown key, did you mean 'lights'? (expected one of name, description, "
          "camera, background, max_depth, lights, materials, objects)");
    CHECK(refusal(with_red(R"(    {"shape": "mesh", "file": "teapot.obj", "material": "red"})")) ==
          "line 4, column 15: objects[0].shape: expected \"sphere\" or \"plane\", got 'mesh' "
          "(no chapter draws triangles yet)");
}

TEST_CASE("scene file errors: a key twice, a material name twice, a material that does not exist")
{
    CHECK(refusal(with_red(kSphereAt + R"([0, 0, 0], "radius": 100, "radius": 50, "material": "red"})")) ==
          "line 4, column 61: objects[0].radius: the key 'radius' is given twice (the first at line 4, column 46)");
    CHECK(refusal("{\n  \"materials\": {\n    \"red\": {\"colour\": [0.8, 0.1, 0.1]},\n"
                  "    \"red\": {\"colour\": [0.9, 0.2, 0.2]}\n  },\n  \"objects\": []\n}\n") ==
          "line 4, column 5: materials.red: a second material named 'red' (the first at line 3, column 5)");
    CHECK(refusal("{\n  \"materials\": {\"chrome\": {\"reflectivity\": 0.8}, \"red\": {}},\n  \"objects\": [\n" +
                  kSphereAt + R"([0, 0, 0], "radius": 100, "material": "chrom"})" + "\n  ]\n}\n") ==
          "line 4, column 73: objects[0].material: no material named 'chrom', did you mean 'chrome'? "
          "(the materials are chrome, red)");
    CHECK(refusal(R"({"objects": [{"shape": "sphere", "centre": [0, 0, 0], "radius": 1, "material": "red"}]})") ==
          "line 1, column 80: objects[0].material: no material named 'red' (the file has no \"materials\")");
}

TEST_CASE("scene file errors: the names a refusal suggests and lists are escaped, and a long list is cut")
{
    // A material's name may hold any character JSON can escape; the message shows it as \xNN,
    // the nearest name included, so that the message stays one printable line.
    CHECK(refusal("{\n  \"materials\": {\"yel\\u0001lw\": {}},\n  \"objects\": [\n" + kSphereAt +
                  R"([0, 0, 0], "radius": 100, "material": "yellow"})" + "\n  ]\n}\n") ==
          "line 4, column 73: objects[0].material: no material named 'yellow', did you mean 'yel\\x01lw'? "
          "(the materials are yel\\x01lw)");
    // Twenty materials m00 to m19: the list names the first twelve and counts the rest.
    std::string materials;
    for (int i = 0; i < 20; ++i) materials += std::string(i ? ", " : "") + "\"m" + (i < 10 ? "0" : "") + std::to_string(i) + "\": {}";
    CHECK(refusal("{\"materials\": {" + materials + "}, \"objects\": [" + kSphereAt +
                  R"([0, 0, 0], "radius": 100, "material": "red"}]})") ==
          "line 1, column 321: objects[0].material: no material named 'red' (the materials are m00, m01, m02, "
          "m03, m04, m05, m06, m07, m08, m09, m10, m11 and 8 more)");
}

TEST_CASE("scene file errors: values out of range, with the range")
{
    CHECK(refusal(with_red(kSphereAt + R"([0, 0, 0], "radius": -100, "material": "red"})")) ==
          "line 4, column 56: objects[0].radius: expected more than 0, got -100");
    CHECK(refusal(with_red(kSphereAt + R"([0, 1e39, 0], "radius": 100, "material": "red"})")) ==
          "line 4, column 39: objects[0].centre[1]: 1e39 is too large for a float (at most 3.4e38)");
    CHECK(refusal(R"({"materials": {"chrome": {"reflectivity": 1.5}}, "objects": []})") ==
          "line 1, column 43: materials.chrome.reflectivity: expected at least 0 and at most 1, got 1.5");
    CHECK(refusal(R"({"background": [0, -0.5, 0], "objects": []})") ==
          "line 1, column 20: background[1]: expected at least 0, got -0.5");
    CHECK(refusal(R"({"max_depth": 17, "objects": []})") == "line 1, column 15: max_depth: expected 0 to 16, got 17");
    const std::string plane = R"(    {"shape": "plane", "point": [0, 200, 0], "normal": )";
    CHECK(refusal(with_red(plane + R"([0, 0, 0], "material": "red"})")) ==
          "line 4, column 56: objects[0].normal: expected a direction (length more than 1e-15 and less than "
          "1e19), got (0, 0, 0)");
    CHECK(refusal(with_red(plane + R"([0, -1, 0], "material": "red",)" + "\n" +
                           R"(     "checker": {"other_colour": [0, 0, 0], "size": 0}})")) ==
          "line 5, column 53: objects[0].checker.size: expected more than 0, got 0");
}

TEST_CASE("scene file errors: a camera that cannot see")
{
    CHECK(refusal("{\n  \"camera\": {\"fov\": 180},\n  \"objects\": []\n}\n") ==
          "line 2, column 21: camera.fov: expected at least 1 and at most 170, got 180");
    CHECK(refusal("{\n  \"camera\": {\"eye\": [0, -100, -600], \"look_at\": [0, -100, -600]},\n  \"objects\": []\n}\n") ==
          "line 2, column 13: camera: look_at must be another point than eye");
    CHECK(refusal("{\n  \"camera\": {\"eye\": [0, -800, 0], \"look_at\": [0, 0, 0], \"up\": [0, -1, 0]},\n"
                  "  \"objects\": []\n}\n") ==
          "line 2, column 13: camera: up must not be zero nor point along the view (from eye to look_at)");
}

TEST_CASE("scene file errors: the limits (nesting depth, lights, values, size) are enforced")
{
    CHECK(refusal(R"({"objects": [], "name": [[[[[[[[[[[[[[[[[["deep"]]]]]]]]]]]]]]]]]]})") ==
          "line 1, column 40: nested more than 16 deep");
    std::string lights = R"({"lights": [)";
    for (std::size_t i = 0; i <= kSceneFileMaxLights; ++i) lights += (i ? ", " : "") + std::string("{\"position\": [0, 0, 0]}");
    CHECK(refusal(lights + R"(], "objects": []})") == "line 1, column 12: lights: more than 100 items");
    // A million and one values fit in 16 MiB: the count is refused before the memory is spent
    // (the root, "objects" and "description" are three of them).
    std::string values = R"({"objects": [], "description": [)";
    for (std::size_t i = 0; i < kSceneFileMaxValues; ++i) values += "0,";
    CHECK(refusal(values + "0]}") == "line 1, column 2000027: more than 1000000 values in the file");
    CHECK(refusal(std::string(kSceneFileMaxBytes + 1, ' ')) == "the file is larger than 16 MiB");
}

TEST_CASE("scene file errors: what a chapter cannot draw names the chapter that can")
{
    const SceneFile mirror = read_scene_text(
        R"({"materials": {"chrome": {"reflectivity": 0.85}, "red": {}},
            "objects": [{"shape": "sphere", "centre": [0, 0, 0], "radius": 100, "material": "red"},
                        {"shape": "sphere", "centre": [250, 0, 0], "radius": 100, "material": "chrome"}]})");
    CHECK(beyond_chapter(mirror, 6, "06_shadows").value_or("") ==
          "line 3, column 25: objects[1] has material 'chrome', which is a mirror (reflectivity 0.85): 06_shadows "
          "draws no reflections (07_reflections and later do)");
    CHECK_FALSE(beyond_chapter(mirror, 7, "07_reflections"));
    const SceneFile glass = read_scene_text(
        R"({"materials": {"glass": {"transparency": 0.95, "refractive_index": 1.5}},
            "objects": [{"shape": "sphere", "centre": [0, 0, 0], "radius": 100, "material": "glass"}]})");
    CHECK(beyond_chapter(glass, 8, "08_antialiasing").value_or("") ==
          "line 2, column 25: objects[0] has material 'glass', which is glass (transparency 0.95): 08_antialiasing "
          "draws no glass (09_refraction and later do)");
    CHECK_FALSE(beyond_chapter(glass, 9, "09_refraction"));
    // The material's name is the file's text, shown as in every other message: cut after 40 bytes.
    const std::string name = "glass of a name longer than forty characters";
    const SceneFile named = read_scene_text(R"({"materials": {")" + name + R"(": {"transparency": 0.95}},
            "objects": [{"shape": "sphere", "centre": [0, 0, 0], "radius": 100, "material": ")" + name + "\"}]}");
    CHECK(beyond_chapter(named, 8, "08_antialiasing").value_or("") ==
          "line 2, column 25: objects[0] has material 'glass of a name longer than forty charac...', which is glass "
          "(transparency 0.95): 08_antialiasing draws no glass (09_refraction and later do)");
}

TEST_CASE("scene file errors: every refusal is one line")
{
    for (const std::string& text : {std::string("{\"name\": \"a\nb\"}"), std::string("{\"objects\": [], \"\x01\": 1}"),
                                    std::string("{\"objects\": [], \"name\": \"\"}")}) {
        const std::string message = refusal(text);
        CHECK(message != "accepted");
        CHECK(message.find('\n') == std::string::npos);
        for (const char c : message) CHECK(static_cast<unsigned char>(c) >= 0x20);
    }
}
