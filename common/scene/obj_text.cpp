// The OBJ file's bytes, its lines and the scan that checks them before tinyobjloader reads
// them (common/scene/obj_text.hpp says why). No tinyobjloader here: obj_file.cpp is the one
// file that uses it.
#include "common/scene/obj_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "common/maths/checks.hpp"
#include "common/scene/json_text.hpp"

namespace raystep::obj_detail {

namespace {

// Closes the file however the read ends.
struct FileDescriptor {
    int fd;
    ~FileDescriptor()
    {
        if (fd >= 0) ::close(fd);
    }
};

[[noreturn]] void refuse(const std::string& path, const std::string& why)
{
    throw SceneError(shown(path) + ": " + why);
}

[[noreturn]] void refuse_line(std::size_t number, const std::string& why)
{
    throw SceneError("line " + std::to_string(number) + ": " + why);
}

// Refused unless it is a regular file: only a regular file has a size to check before reading.
std::size_t regular_file_size(const std::string& path, int fd, std::size_t max_bytes)
{
    struct stat st {};
    if (::fstat(fd, &st) != 0) refuse(path, std::string("cannot read it: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) refuse(path, "it is a folder, not a file");
    if (!S_ISREG(st.st_mode))
        refuse(path, "it is not a regular file (a pipe, a socket or a device?)");
    const auto size = static_cast<std::size_t>(st.st_size);
    if (size > max_bytes)
        refuse(path, std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
                         " a file may have (ObjLimits::max_bytes)");
    return size;
}

std::string_view after_spaces(std::string_view s)
{
    const std::size_t start = s.find_first_not_of(" \t");
    return start == std::string_view::npos ? std::string_view{} : s.substr(start);
}

// The next word of `s`, words being separated by spaces and tabs; `s` moves past it.
std::string_view next_word(std::string_view& s)
{
    s = after_spaces(s);
    const std::size_t end = std::min(s.find_first_of(" \t"), s.size());
    const std::string_view word = s.substr(0, end);
    s.remove_prefix(end);
    return word;
}

std::size_t digits_at(std::string_view s, std::size_t i)
{
    std::size_t n = 0;
    while (i + n < s.size() && s[i + n] >= '0' && s[i + n] <= '9') ++n;
    return n;
}

// A decimal number as tinyobjloader reads it whole: [+-] digits [. digits] [e [+-] digits], or
// [+-] . digits [e ...]. Not "nan", "inf", "0x1p3" or "1,5": tinyobjloader reads those as 0
// (or as 1, stopping at the comma) without a word, so they are refused here.
bool is_decimal(std::string_view s)
{
    std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
    const std::size_t whole = digits_at(s, i);
    i += whole;
    std::size_t fraction = 0;
    if (i < s.size() && s[i] == '.') fraction = digits_at(s, ++i);
    i += fraction;
    if (whole == 0 && fraction == 0) return false;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
        ++i;
        if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
        const std::size_t exponent = digits_at(s, i);
        if (exponent == 0) return false;
        i += exponent;
    }
    return i == s.size();
}

// The three numbers of a "v" or "vn" line, each a decimal that is a finite float. (from_chars
// rounds correctly and ignores the locale; it does not take a leading '+'.)
void check_three_numbers(std::size_t number, std::string_view values, const char* what)
{
    for (int k = 0; k < 3; ++k) {
        const std::string_view word = next_word(values);
        if (word.empty())
            refuse_line(number,
                        std::string("a ") + what + " needs 3 numbers, got " + std::to_string(k));
        const std::string shown_word = json_detail::quoted(word);
        if (!is_decimal(word))
            refuse_line(number,
                        std::string(what) + " coordinate " + shown_word + " is not a number");
        const std::string_view digits = word[0] == '+' ? word.substr(1) : word;
        double value = 0.0;
        const auto [end, error] =
            std::from_chars(digits.data(), digits.data() + digits.size(), value);
        if (error != std::errc{} || !(std::abs(value) <= std::numeric_limits<float>::max()))
            refuse_line(number, std::string(what) + " coordinate " + shown_word +
                                    " is beyond the range of float (3.4e38)");
    }
}

// One index of a corner: a non-zero integer that fits in an int (tinyobjloader reads it with
// atoi, whose result is undefined past that). 1 is the first, -1 the last so far.
bool is_index(std::string_view s)
{
    if (s.starts_with("+-")) return false;  // from_chars would read the "-5" after the '+'
    if (s.starts_with('+')) s.remove_prefix(1);
    int value = 0;
    const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
    return !s.empty() && error == std::errc{} && end == s.data() + s.size() && value != 0;
}

// "v", "v/vt", "v//vn" or "v/vt/vn": a vertex index, then an optional texture coordinate's
// (raystep has no textures yet: checked, then not used) and an optional normal's.
bool is_corner(std::string_view corner)
{
    const std::size_t first = corner.find('/');
    if (!is_index(corner.substr(0, first))) return false;
    if (first == std::string_view::npos) return true;
    const std::string_view rest = corner.substr(first + 1);
    const std::size_t second = rest.find('/');
    const std::string_view texture = rest.substr(0, second);
    if (second == std::string_view::npos) return is_index(texture);
    return (texture.empty() || is_index(texture)) && is_index(rest.substr(second + 1));
}

// The corners of an "f" line, each checked; how many.
std::size_t count_corners(std::size_t number, std::string_view values)
{
    std::size_t corners = 0;
    for (std::string_view word = next_word(values); !word.empty();
         word = next_word(values), ++corners)
        if (!is_corner(word))
            refuse_line(number, "face corner " + json_detail::quoted(word) +
                                    " is not v, v/vt, v//vn or v/vt/vn of non-zero whole numbers");
    if (corners < 3)
        refuse_line(number, "a face needs 3 corners or more, got " + std::to_string(corners));
    return corners;
}

void check_limit(std::size_t count, std::size_t most, const char* what, const char* field)
{
    if (count > most)
        throw SceneError(std::to_string(count) + " " + what + ", more than the " +
                         std::to_string(most) + " a file may have (ObjLimits::" + field + ")");
}

}  // namespace

std::string shown(std::string_view text)
{
    return json_detail::escaped(text, 200);
}

std::string trimmed(std::string_view name)
{
    const std::size_t first = name.find_first_not_of(" \t");
    if (first == std::string_view::npos) return "";
    return std::string(name.substr(first, name.find_last_not_of(" \t") - first + 1));
}

std::string read_bytes(const std::string& path, std::size_t max_bytes)
{
    // Opened without waiting (a pipe with no writer would block the open for ever); reads wait
    // again once it is known to be a regular file.
    const FileDescriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
    if (file.fd < 0) refuse(path, std::string("cannot read it: ") + std::strerror(errno));
    const std::size_t size = regular_file_size(path, file.fd, max_bytes);
    if (::fcntl(file.fd, F_SETFL, 0) != 0)
        refuse(path, std::string("cannot read it: ") + std::strerror(errno));
    std::string bytes;
    bytes.reserve(size);
    char buffer[1 << 16];
    for (;;) {
        const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) refuse(path, std::string("cannot read it: ") + std::strerror(errno));
        if (n == 0) return bytes;
        bytes.append(buffer, static_cast<std::size_t>(n));
        if (bytes.size() > max_bytes)
            refuse(path, "it grew past " + std::to_string(max_bytes) +
                             " bytes while read (ObjLimits::max_bytes)");
    }
}

std::string_view text_of(std::string_view bytes)
{
    if (bytes.starts_with("\xfe\xff") || bytes.starts_with("\xff\xfe"))
        throw SceneError(
            "UTF-16 or UTF-32 text (it starts with a byte order mark): save it as UTF-8 or ASCII");
    const std::size_t nul = bytes.find('\0');
    if (nul != std::string_view::npos) {
        std::size_t line = 1;
        for (std::size_t i = 0; i < nul; ++i) line += bytes[i] == '\n' ? 1 : 0;
        refuse_line(
            line,
            "a NUL byte, which text does not have (UTF-16 or UTF-32?): save it as UTF-8 or ASCII");
    }
    return bytes.starts_with("\xef\xbb\xbf") ? bytes.substr(3) : bytes;
}

LineKind kind_of(std::string_view line)
{
    std::string_view rest = line;
    const std::string_view keyword = next_word(rest);
    if (keyword == "v") return LineKind::vertex;
    if (keyword == "vn") return LineKind::normal;
    if (keyword == "f") return LineKind::face;
    if (keyword == "l") return LineKind::line;
    if (keyword == "p") return LineKind::point;
    if (keyword == "usemtl") return LineKind::usemtl;
    return LineKind::other;
}

Counts scan(std::string_view text, const ObjLimits& limits)
{
    Counts c;
    for_each_line(text, [&](std::size_t number, std::string_view line) {
        check_exponents(number, line);
        std::string_view values = after_spaces(line);
        next_word(values);  // the keyword
        switch (kind_of(line)) {
            case LineKind::vertex:
                check_three_numbers(number, values, "vertex");
                ++c.vertices;
                break;
            case LineKind::normal:
                check_three_numbers(number, values, "normal");
                ++c.normals;
                break;
            case LineKind::face: {
                const std::size_t corners = count_corners(number, values);
                ++c.faces;
                c.triangles += corners - 2;
                c.polygons += corners > 3 ? 1 : 0;
                break;
            }
            case LineKind::line:
                ++c.lines;
                break;
            case LineKind::point:
                ++c.points;
                break;
            case LineKind::usemtl:
                ++c.usemtls;
                break;
            case LineKind::other:
                break;
        }
        return true;
    });
    check_limit(c.vertices, limits.max_vertices, "vertices", "max_vertices");
    check_limit(c.normals, limits.max_vertices, "normals", "max_vertices");
    check_limit(c.faces, limits.max_faces, "faces", "max_faces");
    check_limit(c.triangles, limits.max_triangles, "triangles in its faces", "max_triangles");
    return c;
}

std::string where(std::string_view text, LineKind kind, std::size_t n)
{
    std::string found;
    std::size_t seen = 0;
    for_each_line(text, [&](std::size_t number, std::string_view line) {
        if (kind_of(line) != kind || seen++ != n) return true;
        found = "line " + std::to_string(number) + " (" + json_detail::quoted(line, 60) + "): ";
        return false;
    });
    return found;
}

}  // namespace raystep::obj_detail
