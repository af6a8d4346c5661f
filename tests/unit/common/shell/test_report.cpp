// The JSON report (common/shell/report.hpp) is valid JSON whatever the paths in it hold:
// JSON text must be UTF-8, so a byte that is not is written as the characters \xNN.
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include "common/shell/report.hpp"
#include "common/shell/errors.hpp"

using namespace raystep;

namespace {

bool valid_utf8(const std::string& text)
{
    for (std::size_t i = 0; i < text.size();) {
        const std::size_t length = utf8_length(text, i);
        if (length == 0) return false;
        i += length;
    }
    return true;
}

std::string json_of(const std::string& value)
{
    Report report("prog");
    report.text("image", "image written", value);
    return report.json();
}

}  // namespace

TEST_CASE("a path with bytes that are not UTF-8 still gives valid JSON")
{
    const std::string json = json_of("\xff.png");
    CHECK(valid_utf8(json));
    CHECK(json.find("\"image\": \"\\\\xff.png\"") != std::string::npos);
    CHECK(valid_utf8(json_of("a\xc3(b\xe2\x82")));
}

TEST_CASE("UTF-8, quotes, backslashes and control characters in a JSON string")
{
    CHECK(json_of("caf\xc3\xa9.png").find("\"caf\xc3\xa9.png\"") != std::string::npos);
    CHECK(json_of("a\"b\\c").find("\"a\\\"b\\\\c\"") != std::string::npos);
    CHECK(json_of("a\nb\x7f").find("\"a\\u000ab\\u007f\"") != std::string::npos);
}

TEST_CASE("the printed table shows a path's escape codes and newlines as \\xNN; the JSON keeps them")
{
    Report report("prog");
    report.heading("prog: \x1b[2J a heading");
    report.text("image", "image written", "a\x1b[2Jb\n.png (8x8)");
    std::ostringstream table;
    report.print(table);
    CHECK(table.str() == "prog: \\x1b[2J a heading\n  image written  a\\x1b[2Jb\\x0a.png (8x8)\n");
    CHECK(report.json().find("\"a\\u001b[2Jb\\u000a.png (8x8)\"") != std::string::npos);
}
