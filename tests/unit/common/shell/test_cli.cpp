// The shared command line (common/shell/cli.hpp): what it accepts, and the exact message for what
// it does not. tests/unit/common/shell/test_bad_inputs.cpp runs the whole table of bad inputs
// through it; these cover the parts a chapter adds (add_int, add_string, add_output, positionals).
#include <doctest/doctest.h>

#include <initializer_list>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/shell/cli.hpp"

using namespace raystep;

namespace {

struct Parsed {
    Options options;
    int count = 3;
    std::string mode = "fast";
    bool verbose = false;
    bool ran = false;     // parse() returned true (not --help)
    std::string error;    // the UsageError's message, if any
};

Parsed parse(std::initializer_list<const char*> words, bool positionals = false)
{
    std::vector<std::string> storage{"prog"};
    for (const char* w : words) storage.emplace_back(w);
    std::vector<char*> argv;
    for (std::string& s : storage) argv.push_back(s.data());
    argv.push_back(nullptr);
    Parsed p;
    CommandLine cli("prog", "a test program");
    cli.add_int("--count", &p.count, -5, 5, "a number");
    cli.add_string("--mode", &p.mode, "MODE", "how", {"fast", "slow"});
    cli.add_switch("--verbose", &p.verbose, "say more");
    if (positionals) cli.allow_positionals("[cases FILE]", 2);
    try {
        p.ran = cli.parse(static_cast<int>(storage.size()), argv.data(), p.options);
    } catch (const UsageError& e) {
        p.error = e.what();
    }
    return p;
}

}  // namespace

TEST_CASE("the defaults, and every flag in both spellings")
{
    const Parsed d = parse({});
    CHECK(d.ran);
    CHECK(d.options.width == 640);
    CHECK(d.options.height == 480);
    CHECK(d.options.out == "prog.png");
    CHECK(d.options.frames == 1);
    const Parsed p = parse({"--size", "16384x4096", "--out=a.png", "--frames=7", "--json", "a.json",
                            "--quiet", "--count=-5", "--mode", "slow", "--verbose"});
    REQUIRE(p.error == "");
    CHECK(p.options.width == 16384);
    CHECK(p.options.height == 4096);  // exactly the pixel budget
    CHECK(p.options.out == "a.png");
    CHECK(p.options.frames == 7);
    CHECK(p.options.json == "a.json");
    CHECK(p.options.quiet);
    CHECK(p.count == -5);
    CHECK(p.mode == "slow");
    CHECK(p.verbose);
}

TEST_CASE("--help and -h stop the program without error")
{
    std::ostringstream usage;  // the usage goes to stdout: keep it out of the test log
    std::streambuf* const saved = std::cout.rdbuf(usage.rdbuf());
    CHECK_FALSE(parse({"--help"}).ran);
    CHECK_FALSE(parse({"--size", "1x1", "-h"}).ran);
    CHECK(parse({"--help"}).error == "");
    std::cout.rdbuf(saved);
    CHECK(usage.str().rfind("usage: prog [options]\n", 0) == 0);
}

TEST_CASE("a chapter's own flags get the same strict checks")
{
    CHECK(parse({"--count", "6"}).error == "--count: 6 is out of range (-5 to 5)");
    CHECK(parse({"--count", "-6"}).error == "--count: -6 is out of range (-5 to 5)");
    CHECK(parse({"--count", "0x1"}).error == "--count: expected a whole number, got '0x1'");
    CHECK(parse({"--count", " 1"}).error == "--count: expected a whole number, got ' 1'");
    CHECK(parse({"--mode", "medium"}).error == "--mode: 'medium' is not one of fast, slow");
    CHECK(parse({"--mode="}).error == "--mode: '' is not one of fast, slow");
    CHECK(parse({"--verbose=1"}).error == "--verbose takes no value");
    CHECK(parse({"--mode"}).error == "--mode: missing value (expected MODE)");
}

TEST_CASE("positionals: refused unless the chapter allows them, and then only so many")
{
    CHECK(parse({"cases"}).error == "unexpected argument 'cases' (see --help)");
    const Parsed p = parse({"cases", "--quiet", "file.txt"}, true);
    REQUIRE(p.error == "");
    CHECK(p.options.positionals == std::vector<std::string>{"cases", "file.txt"});
    CHECK(parse({"a", "b", "c"}, true).error == "unexpected argument 'c' (see --help)");
    CHECK(parse({"-"}, true).error == "");  // a lone "-" (stdin) is a word, not an option
    CHECK(parse({"-x"}, true).error == "unknown option '-x' (see --help)");
}

TEST_CASE("the size limits are where --help says they are")
{
    CHECK(parse({"--size", "16384x1"}).error == "");
    CHECK(parse({"--size", "1x16384"}).error == "");
    CHECK(parse({"--size", "8192x8192"}).error == "");
    CHECK(parse({"--size", "8192x8193"}).error == "--size: 8192x8193 is more than 67108864 pixels");
    CHECK(parse({"--size", "16384x4097"}).error == "--size: 16384x4097 is more than 67108864 pixels");
    CHECK(parse({"--size", "x480"}).error ==
          "--size: expected WxH with each side 1 to 16384, got 'x480'");
    CHECK(parse({"--size", "640X480"}).error == "--size: expected WxH (e.g. 640x480), got '640X480'");
}

TEST_CASE("a message quoting the user's text stays one line")
{
    CHECK(parse({"--size", "64x4\n8"}).error ==
          "--size: expected WxH with each side 1 to 16384, got '64x4\\x0a8'");
    CHECK(parse({"--bo\rgus"}).error == "unknown option '--bo\\x0dgus' (see --help)");
    CHECK(printable("tab\there") == "tab\\x09here");
    CHECK(printable("caf\xc3\xa9") == "caf\xc3\xa9");  // UTF-8 is text, not control
}

TEST_CASE("parsing looks at no file: outputs are recorded, to be checked by the mode")
{
    const Parsed p = parse({"--out", "/", "--json", "/no/such/folder/x.json"});
    CHECK(p.error == "");
    CHECK(p.options.out == "/");
    REQUIRE(p.options.outputs.size() == 1);
    CHECK(p.options.outputs[0].role == "--json");
    CHECK(p.options.outputs[0].path == "/no/such/folder/x.json");
    CHECK(parse({}).options.outputs.empty());
}

TEST_CASE("a chapter's output flag takes a path like --out, and is recorded after --json")
{
    CommandLine cli("prog", "test");
    std::string plot;
    cli.add_output("--plot", &plot, "an SVG");
    Options options;
    std::vector<std::string> words{"prog", "--plot", "p.svg", "--json", "r.json"};
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    REQUIRE(cli.parse(static_cast<int>(argv.size()), argv.data(), options));
    CHECK(plot == "p.svg");
    REQUIRE(options.outputs.size() == 2);
    CHECK(options.outputs[0].describe() == "--json 'r.json'");
    CHECK(options.outputs[1].describe() == "--plot 'p.svg'");
    CommandLine again("prog", "test");
    again.add_output("--plot", &plot, "an SVG");
    std::vector<std::string> dash{"prog", "--plot", "-"};
    std::vector<char*> dash_argv;
    for (std::string& w : dash) dash_argv.push_back(w.data());
    Options other;
    CHECK_THROWS_WITH_AS(again.parse(3, dash_argv.data(), other),
                         "--plot: '-' is not a file name here (for stdout give /dev/stdout; for a file of that name, ./-)",
                         UsageError);
}

TEST_CASE("C1 controls and bytes that are not UTF-8 are escaped; long text is cut")
{
    CHECK(printable("a\xc2\x9b" "2J") == "a\\xc2\\x9b2J");  // CSI, the C1 form of ESC [
    CHECK(printable("\xc2\xa0") == "\xc2\xa0");           // U+00A0 is text
    CHECK(printable("\xff.png") == "\\xff.png");
    CHECK(printable("\xe2\x82") == "\\xe2\\x82");         // a character cut short
    CHECK(printable("\xc0\xaf") == "\\xc0\\xaf");         // an overlong '/'
    CHECK(printable("\xed\xa0\x80") == "\\xed\\xa0\\x80"); // a UTF-16 surrogate
    CHECK(printable("\xf0\x9f\x98\x80") == "\xf0\x9f\x98\x80");
    CHECK(printable("\x7f") == "\\x7f");
    const std::string long_line(100000, 'a');
    CHECK(printable(long_line) == std::string(kMaxEchoed, 'a') + "...");
    CHECK(printable(std::string(kMaxEchoed, 'a')) == std::string(kMaxEchoed, 'a'));
    // Cut at a character, never inside one.
    const std::string accents = std::string(kMaxEchoed - 1, 'a') + "\xc3\xa9\xc3\xa9";
    CHECK(printable(accents) == std::string(kMaxEchoed - 1, 'a') + "\xc3\xa9...");
}

TEST_CASE("'-' and '--' are not taken as file names")
{
    CHECK(parse({"--out", "-"}).error ==
          "--out: '-' is not a file name here (for stdout give /dev/stdout; for a file of that name, ./-)");
    CHECK(parse({"--json=-"}).error ==
          "--json: '-' is not a file name here (for stdout give /dev/stdout; for a file of that name, ./-)");
    CHECK(parse({"--out", "--"}).error == "--out: missing value (expected PATH)");
    CHECK(parse({"--out=--"}).error ==
          "--out: '--' is not a file name here (for stdout give /dev/stdout; for a file of that name, ./--)");
    CHECK(parse({"--out", "./-"}).error == "");
}

TEST_CASE("a mode refuses the flags it does not use, and only those given")
{
    CommandLine cli("prog", "test");
    bool steps = false;
    cli.add_switch("--steps", &steps, "a mode");
    Options options;
    std::vector<std::string> words{"prog", "--steps", "--frames", "3", "--json", "s.json"};
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    REQUIRE(cli.parse(static_cast<int>(argv.size()), argv.data(), options));
    CHECK(cli.given("--steps"));
    CHECK(cli.given("--json"));
    CHECK_FALSE(cli.given("--out"));  // its default does not count
    CHECK_NOTHROW(cli.refuse_in_mode("--steps", {"--out", "--quiet"}));
    try {
        cli.refuse_in_mode("--steps", {"--out", "--json"});
        FAIL("--json was accepted");
    } catch (const UsageError& e) {
        CHECK(std::string(e.what()) == "--json: not used in --steps mode");
    }
}
