// Introduced in chapter 12 (triangles).
// The OBJ file's text before tinyobjloader reads it (obj_text.cpp): its bytes, read with a
// limit; its lines, split and sorted by keyword exactly as tinyobjloader does; and one pass
// over them that refuses what tinyobjloader would read wrong without a word (it reads "nan" as
// 0 and turns an index too big for an int into another index) and counts what the file holds,
// so the limits are checked and the memory reserved before anything is built. Part of the
// library raystep_obj_files, behind common/scene/obj_file.hpp.
#pragma once

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

#include "common/scene/json_text.hpp"
#include "common/scene/obj_file.hpp"

namespace raystep::obj_detail {

// The path, or a name from the file, inside a message: one printable line, cut if long.
std::string shown(std::string_view text);

// A name without the spaces and tabs around it.
std::string trimmed(std::string_view name);

// The file's bytes: a regular file of at most max_bytes (checked on its size before reading,
// and again while reading, in case it grows), else a SceneError "PATH: why".
std::string read_bytes(const std::string& path, std::size_t max_bytes);

// The text tinyobjloader should read: refused if it is UTF-16 or UTF-32 (a byte order mark, or
// a NUL byte, which text never has), without the UTF-8 byte order mark if it has one (else
// tinyobjloader would not know its first line's keyword). Throws SceneError "line N: why".
std::string_view text_of(std::string_view bytes);

// The kinds of line that matter here, by their keyword: the first word after any spaces and
// tabs, followed by a space or a tab (tinyobjloader's test). A keyword alone on its line has no
// values; it is sorted by its keyword too, so that the scan can refuse it.
enum class LineKind { vertex, normal, face, line, point, usemtl, other };
LineKind kind_of(std::string_view line);

// Calls visit(number, line) for each line, numbered from 1. A line ends at "\n", "\r\n" or a
// lone "\r", as it does for tinyobjloader, so that both count the same lines.
template <typename Visit>
void for_each_line(std::string_view text, Visit visit)
{
    std::size_t number = 0, start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find_first_of("\r\n", start);
        const std::size_t stop = end == std::string_view::npos ? text.size() : end;
        if (!visit(++number, text.substr(start, stop - start))) return;
        start = stop + (stop < text.size() && text.compare(stop, 2, "\r\n") == 0 ? 2 : 1);
    }
}

// Where in a line tinyobjloader's number reader (tryParseDouble, for every number of a .obj or
// a .mtl) would overflow an int, or npos. It reads an exponent digit by digit, the int so far
// times 10 plus the digit, and gives up once the int passes 214748364; but it checks that
// before the step and not after, so an exponent whose digits (past its leading zeros) start
// 2147483648 or 2147483649 takes the int past its largest value, 2147483647: undefined
// behaviour, whatever comes next (tests/fuzz/fuzz_obj.cpp found "Ka .e2147483648" in a .mtl).
// It reads an exponent after a digit or a '.'.
inline std::size_t overflowing_exponent(std::string_view line)
{
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {
        const char before = line[i - 1];
        if ((line[i] != 'e' && line[i] != 'E') ||
            !((before >= '0' && before <= '9') || before == '.'))
            continue;
        std::size_t digits = i + (line[i + 1] == '+' || line[i + 1] == '-' ? 2 : 1);
        while (digits < line.size() && line[digits] == '0') ++digits;
        const std::string_view start = line.substr(std::min(digits, line.size()), 10);
        if (start == "2147483648" || start == "2147483649") return i;
    }
    return std::string_view::npos;
}

// Refuses a line with such a number. Every line, of the .obj (scan) and of the .mtl
// (obj_file.cpp), names and comments too: simpler than following which of tinyobjloader's
// keywords read numbers, and no file meant to be drawn has such an exponent. Throws
// SceneError "line N: why".
inline void check_exponents(std::size_t number, std::string_view line)
{
    const std::size_t at = overflowing_exponent(line);
    if (at == std::string_view::npos) return;
    const std::size_t start = line.find_last_of(" \t", at) + 1;  // npos + 1: the line's start
    const std::string_view word = line.substr(start, line.find_first_of(" \t", at) - start);
    throw SceneError("line " + std::to_string(number) + ": the exponent of " +
                     json_detail::quoted(word) + " overflows tinyobjloader's int");
}

// The same for every line of a text: a .mtl's, which is not scanned otherwise (obj_file.hpp).
inline void check_exponents(std::string_view text)
{
    for_each_line(text, [](std::size_t number, std::string_view line) {
        check_exponents(number, line);
        return true;
    });
}

// What the scan counted.
struct Counts {
    std::size_t vertices = 0, normals = 0, faces = 0, triangles = 0, polygons = 0;
    std::size_t lines = 0, points = 0, usemtls = 0;
};

// One pass over the text: every "v" and "vn" line has three numbers (each a finite float),
// every "f" line three corners or more, each "v", "v/vt", "v//vn" or "v/vt/vn" of non-zero
// integers; then the counts against the limits. Throws SceneError "line N: why".
Counts scan(std::string_view text, const ObjLimits& limits);

// "line N: " for the n-th line (from 0) of this kind, with the line itself, for a message
// about something found after the scan. Found by counting again: only an error pays for it.
std::string where(std::string_view text, LineKind kind, std::size_t n);

}  // namespace raystep::obj_detail
