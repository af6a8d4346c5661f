// The progress line (common/shell/progress.hpp): silent for short work and when not on a terminal,
// an ETA from the rate so far, and the line erased at the end.
#include <doctest/doctest.h>

#include <sstream>

#include "common/shell/progress.hpp"

using namespace raystep;

TEST_CASE("the progress line: counts, percentage and the time left from the rate so far")
{
    const Progress p("02_closest_hit", "frame", 10, nullptr);
    CHECK(p.line(3, 2100.0) == "02_closest_hit: frame 3 of 10 (30%), 2.1 s so far, about 4.9 s left");
    CHECK(p.line(10, 7000.0) == "02_closest_hit: frame 10 of 10 (100%), 7.0 s so far, about 0.0 s left");
    CHECK(p.line(0, 1500.0) == "02_closest_hit: frame 0 of 10 (0%), 1.5 s so far, time left unknown");
    CHECK(p.line(12, 1000.0) == "02_closest_hit: frame 10 of 10 (100%), 1.0 s so far, about 0.0 s left");
}

TEST_CASE("the delay before the first line: a second, or the milliseconds the tests set")
{
    CHECK(progress_delay_ms(nullptr) == 1000.0);
    CHECK(progress_delay_ms("") == 1000.0);
    CHECK(progress_delay_ms("100") == 100.0);
    CHECK(progress_delay_ms("0") == 0.0);
    CHECK(progress_delay_ms("60000") == 60000.0);
    for (const char* not_a_delay : {"60001", "-5", "+5", " 5", "5 ", "5ms", "1e3", "0x10", "abc"}) {
        CAPTURE(not_a_delay);
        CHECK(progress_delay_ms(not_a_delay) == 1000.0);
    }
}

TEST_CASE("nothing is printed before the delay, something after it, and it is erased at the end")
{
    std::ostringstream quiet_out;
    {
        Progress p("prog", "row", 100, &quiet_out, 1e9);  // the delay never passes
        for (int i = 0; i < 100; ++i) p.advance();
    }
    CHECK(quiet_out.str().empty());

    std::ostringstream out;
    {
        Progress p("prog", "row", 4, &out, 0.0);
        p.advance();
        CHECK(out.str().rfind("\rprog: row 1 of 4 (25%)", 0) == 0);
        p.advance(3);  // within 200 ms of the last line: not printed again
    }
    const std::string s = out.str();
    CHECK(s.find("row 4 of 4") == std::string::npos);
    REQUIRE(s.size() > 2);
    CHECK(s.back() == '\r');  // erased: the cursor is back at the start of a blank line
    CHECK(s.find("prog: row 1 of 4") != std::string::npos);
}

TEST_CASE("a phase names what is being done and counts its own steps and time")
{
    std::ostringstream out;
    Progress p("03_algebraic_vs_geometric", "family", 13, &out, 0.0);
    p.phase("timing the methods", "family", 13);
    CHECK(p.line(3, 2100.0) ==
          "03_algebraic_vs_geometric: timing the methods: family 3 of 13 (23%), 2.1 s so far, about 7.0 s left");
    p.advance(3);
    CHECK(out.str().find("timing the methods: family 3 of 13") != std::string::npos);
    p.phase("drawing the pictures", "picture", 4);
    CHECK(p.line(1, 1000.0) ==
          "03_algebraic_vs_geometric: drawing the pictures: picture 1 of 4 (25%), 1.0 s so far, about 3.0 s left");
    p.clear();
    const std::string s = out.str();
    CHECK(s.back() == '\r');
}

TEST_CASE("a printed line leaves a signal the text that erases it; clearing takes it back")
{
    std::ostringstream out;
    {
        Progress p("prog", "row", 4, &out, 0.0);
        p.advance();
        const std::size_t length = interrupt::g_erase_length.load();
        REQUIRE(length > 2);
        const std::string erase(interrupt::g_erase, length);
        std::string blank = "\r";
        blank.append(length - 2, ' ');
        blank += '\r';
        CHECK(erase == blank);
        const std::string printed = out.str();
        REQUIRE(printed.size() > 1);
        CHECK(length - 2 == printed.size() - 1);  // as wide as the line after its "\r"
    }
    CHECK(interrupt::g_erase_length.load() == 0);
}
