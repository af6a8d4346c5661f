// The OBJ reader (common/scene/obj_file.cpp) on bad files, written into a scratch folder: each
// refused with one line that names the file, and the line of the file where that applies, as
// a SceneError. And the limits of ObjLimits, each checked before the memory is taken.
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "tests/unit/support/obj_files.hpp"
#include "tests/unit/support/scratch_files.hpp"

using namespace raystep;
using namespace obj_test;

namespace {

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

TEST_CASE("obj file errors: numbers that are not finite floats, with their line")
{
    const fs::path dir = scratch::fresh_folder("obj-numbers");
    CHECK(refusal_of_text(dir, "v nan 0 0\n") == "line 1: vertex coordinate 'nan' is not a number");
    CHECK(refusal_of_text(dir, "# a comment\nv 0 -inf 0\n") ==
          "line 2: vertex coordinate '-inf' is not a number");
    CHECK(refusal_of_text(dir, "v 0 0 1,5\n") == "line 1: vertex coordinate '1,5' is not a number");
    CHECK(refusal_of_text(dir, "v 1e39 0 0\n") ==
          "line 1: vertex coordinate '1e39' is beyond the range of float (3.4e38)");
    CHECK(refusal_of_text(dir, "v 1e9999999999 0 0\n") ==  // tinyobjloader: 0
          "line 1: vertex coordinate '1e9999999999' is beyond the range of float (3.4e38)");
    CHECK(refusal_of_text(dir, kTriangle + "vn 0 NaN 1\n") ==
          "line 4: normal coordinate 'NaN' is not a number");
    CHECK(refusal_of_text(dir, "v 1 2\n") == "line 1: a vertex needs 3 numbers, got 2");
    CHECK(refusal_of_text(dir, "v\n") == "line 1: a vertex needs 3 numbers, got 0");
    // Digits the scan accepts but tinyobjloader's arithmetic does not: 0 times 5^999.
    CHECK(refusal_of_text(dir, "v 1 1 1\r\nv 0e999 0 0\r\n") ==
          "line 2 ('v 0e999 0 0'): tinyobjloader reads it as (nan, 0, 0), not three finite floats");
    // An exponent that overflows tinyobjloader's int, undefined behaviour (found by
    // tests/fuzz/fuzz_obj.cpp): on any line, and in a .mtl, where the file is not read. Its
    // neighbours 2147483647 and 2147483650 are read without overflow, as infinity and as no
    // number.
    const std::string overflows = "' overflows tinyobjloader's int";
    CHECK(refusal_of_text(dir, "v 0e2147483648 0 0\n") ==
          "line 1: the exponent of '0e2147483648" + overflows);
    CHECK(refusal_of_text(dir, kTriangle + "v 1 1 1 1E+0002147483649\n") ==
          "line 4: the exponent of '1E+0002147483649" + overflows);
    CHECK(refusal_of_text(dir, kTriangle + "vt 0.5 -.e-21474836480\n") ==
          "line 4: the exponent of '-.e-21474836480" + overflows);
    CHECK(refusal_of_text(dir, kTriangle + "vt 1e2147483647 1e2147483650\nf 1 2 3\n") == "loads");
    write(dir, "x.mtl", "newmtl m\nKa .e2147483648\n");
    const ObjFile mtl =
        read_obj_file(write(dir, "m.obj", "mtllib x.mtl\n" + kTriangle + "f 1 2 3\n").string());
    CHECK(mtl.stats.warnings.at(0) ==
          "material file not read, so its materials are raystep's default: x.mtl: line 2: the "
          "exponent of '.e2147483648" +
              overflows);
    fs::remove_all(dir);
}

TEST_CASE("obj file errors: faces with indices that are out of range, zero, or not numbers")
{
    const fs::path dir = scratch::fresh_folder("obj-indices");
    CHECK(refusal_of_text(dir, kTriangle + "f 1 2 4\n") ==
          "line 4 ('f 1 2 4'): vertex 4 does not exist (the file has 3)");
    CHECK(refusal_of_text(dir, kTriangle + "f -1 -2 -4\n") ==
          "line 4 ('f -1 -2 -4'): vertex -4 does not exist (3 come before this line)");
    CHECK(refusal_of_text(dir, "f -1 -2 -3\n" + kTriangle) ==
          "line 1 ('f -1 -2 -3'): vertex -1 does not exist (0 come before this line)");
    CHECK(refusal_of_text(dir, kTriangle + "vn 0 0 1\nf 1//1 2//2 3//1\n") ==
          "line 5 ('f 1//1 2//2 3//1'): normal 2 does not exist (the file has 1)");
    CHECK(refusal_of_text(dir, kTriangle + "f 1 2\n") ==
          "line 4: a face needs 3 corners or more, got 2");
    CHECK(refusal_of_text(dir, kTriangle + "f\n") ==
          "line 4: a face needs 3 corners or more, got 0");
    const std::string corner_message =
        " is not v, v/vt, v//vn or v/vt/vn of non-zero whole numbers";
    CHECK(refusal_of_text(dir, kTriangle + "f 0 1 2\n") ==
          "line 4: face corner '0'" + corner_message);
    CHECK(refusal_of_text(dir, kTriangle + "f 1 2 4294967298\n") ==
          "line 4: face corner '4294967298'" + corner_message);
    CHECK(refusal_of_text(dir, kTriangle + "f 1 2 +-3\n") ==  // atoi: 0
          "line 4: face corner '+-3'" + corner_message);
    CHECK(refusal_of_text(dir, kTriangle + "f 1 2 +3\n") == "loads");
    CHECK(refusal_of_text(dir, kTriangle + "f 1 2 3 # the end\n") ==
          "line 4: face corner '#'" + corner_message);
    CHECK(refusal_of_text(dir, kTriangle + "f 1/1/1/1 2 3\n") ==
          "line 4: face corner '1/1/1/1'" + corner_message);
    CHECK(refusal_of_text(dir, kTriangle + "f 1/ 2 3\n") ==
          "line 4: face corner '1/'" + corner_message);
    // Forward references are allowed: the vertices exist by the end of the file.
    CHECK(refusal_of_text(dir, "f 1 2 3\n" + kTriangle) == "loads");
    fs::remove_all(dir);
}

TEST_CASE("obj file errors: files with nothing to draw, or that are not text")
{
    const fs::path dir = scratch::fresh_folder("obj-empty");
    CHECK(refusal_of_text(dir, "") == "no triangles: no faces, only 0 vertices");
    CHECK(refusal_of_text(dir, "# only a comment") == "no triangles: no faces, only 0 vertices");
    CHECK(refusal_of_text(dir, kTriangle + "l 1 2 3\np 1\n") ==
          "no triangles: no faces, only 1 lines and 1 points, which a ray cannot hit");
    CHECK(refusal_of_text(dir, "v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n") ==
          "no triangles: every triangle of its 1 faces has zero area");
    CHECK(refusal_of_text(dir, std::string("\xff\xfev\0 \0", 6)) ==
          "UTF-16 or UTF-32 text (it starts with a byte order mark): save it as UTF-8 or ASCII");
    CHECK(refusal_of_text(dir, kTriangle + std::string("v\0 \0", 4)) ==
          "line 4: a NUL byte, which text does not have (UTF-16 or UTF-32?): save it as UTF-8 or "
          "ASCII");
    CHECK(refusal_of_text(dir, "\xef\xbb\xbf" + kTriangle + "f 1 2 3\n") ==
          "loads");  // UTF-8's mark is skipped
    fs::remove_all(dir);
}

TEST_CASE("obj file errors: paths that are not a readable file")
{
    const fs::path dir = scratch::fresh_folder("obj-paths");
    const std::string missing = (dir / "missing.obj").string();
    CHECK(refusal(missing) == missing + ": cannot read it: No such file or directory");
    CHECK(refusal(dir.string()) == dir.string() + ": it is a folder, not a file");
    const std::string fifo = (dir / "pipe.obj").string();
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK(refusal(fifo) == fifo + ": it is not a regular file (a pipe, a socket or a device?)");
    const std::string line_feed = (dir / "a\nb.obj").string();  // still one line
    CHECK(refusal(line_feed) ==
          dir.string() + "/a\\x0ab.obj: cannot read it: No such file or directory");
    // A .mtl that cannot be read is a warning: here one that would never end, beside the OBJ
    // file by a link (a name that leaves the folder is not even opened).
    REQUIRE(::symlink("/dev/zero", (dir / "zero.mtl").c_str()) == 0);
    const ObjFile endless = read_obj_file(
        write(dir, "endless.obj", "mtllib zero.mtl\n" + kTriangle + "f 1 2 3\n").string());
    CHECK(endless.stats.warnings.at(0) ==
          "material file not read, so its materials are raystep's default: " + (dir / "zero.mtl").string() +
              ": it is not a regular file (a pipe, a socket or a device?)");
    for (const std::string name : {"/dev/zero", "/proc/kmsg", "../x.mtl", "a/../../x.mtl"}) {
        CAPTURE(name);
        const ObjFile outside =
            read_obj_file(write(dir, "outside.obj", "mtllib " + name + "\n" + kTriangle + "f 1 2 3\n").string());
        CHECK(outside.stats.warnings.at(0) ==
              "material file not read, so its materials are raystep's default: " + name +
                  ": not below the OBJ file's folder (an absolute path or '..')");
    }
    fs::remove_all(dir);
}

TEST_CASE("obj file errors: the limits, checked before the memory is taken")
{
    const fs::path dir = scratch::fresh_folder("obj-limits");
    std::string eleven = kTriangle;
    for (int i = 0; i < 11; ++i) eleven += "f 1 2 3\n";
    ObjLimits faces;
    faces.max_faces = 10;
    CHECK(refusal_of_text(dir, eleven, faces) ==
          "11 faces, more than the 10 a file may have (ObjLimits::max_faces)");
    ObjLimits bytes;
    bytes.max_bytes = 100;
    CHECK(refusal_of_text(dir, eleven, bytes) ==
          std::to_string(eleven.size()) +
              " bytes, more than the 100 a file may have (ObjLimits::max_bytes)");
    ObjLimits vertices;
    vertices.max_vertices = 2;
    CHECK(refusal_of_text(dir, eleven, vertices) ==
          "3 vertices, more than the 2 a file may have (ObjLimits::max_vertices)");
    ObjLimits triangles;
    triangles.max_triangles = 10;
    std::string thirteen = "v 0 0 0\nf";
    for (int i = 0; i < 13; ++i) thirteen += " 1";
    CHECK(refusal_of_text(dir, thirteen + "\n", triangles) ==
          "11 triangles in its faces, more than the 10 a file may have (ObjLimits::max_triangles)");
    fs::remove_all(dir);
}

TEST_CASE("obj file errors: long lines cost their length, no more")
{
    // A face of 20,000 corners (a circle: convex) on one line of about 120 KB, and a comment
    // line of 16 MiB: read and fanned into n - 2 triangles, with no limit on a line's length
    // (the file's size bounds it). How long it takes is measured, not asserted: with
    // 200,000 corners it took 0.6 s in Release, about two minutes under the sanitizers.
    const fs::path dir = scratch::fresh_folder("obj-long");
    const std::size_t n = 20000;
    // Appended piece by piece: g++ 12 warns falsely (-Wrestrict, GCC bug 105651) on "# " + a
    // string, and on " " + one.
    std::string text = "# ";
    text.append(std::size_t{16} << 20, 'x');
    text += "\n";
    for (std::size_t i = 0; i < n; ++i) {
        const double a = 2.0 * 3.141592653589793 * double(i) / double(n);
        text += "v ";
        text += std::to_string(std::cos(a));
        text += ' ';
        text += std::to_string(std::sin(a));
        text += " 0\n";
    }
    text += "f";
    for (std::size_t i = 1; i <= n; ++i) {
        text += ' ';
        text += std::to_string(i);
    }
    const fs::path path = write(dir, "circle.obj", text + "\n");
    const ObjFile circle = read_obj_file(path.string());
    CHECK(circle.stats.faces == 1);
    CHECK(circle.stats.triangles + circle.stats.zero_area_dropped == n - 2);
    fs::remove_all(dir);
}
