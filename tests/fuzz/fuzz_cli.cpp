// libFuzzer target: the command-line parser (common/shell/cli.hpp).
// Bytes -> an argv (words split at NUL bytes; the first byte picks whether positionals are
// allowed). Properties: parse() returns or throws UsageError, nothing else (it looks at no
// file: where outputs lead is check_outputs's, after it); every message is one non-empty
// line of bounded length; a successful parse leaves every option within its stated limits,
// and every output flag given recorded with a path that is a file's name.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "tests/fuzz/fuzz_words.hpp"
#include "common/shell/cli.hpp"

namespace {

[[noreturn]] void fail(const char* what, const std::string& detail)
{
    std::cerr << "fuzz_cli: " << what << ": " << detail << "\n";
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    if (size == 0) return 0;
    silence_stdout();

    const bool positionals = (data[0] & 1) != 0;
    FuzzedCommandLine line = command_line_from(data, size, "fuzzed");
    if (line.words.size() > 64) return 0;

    raystep::CommandLine cli("fuzzed", "a program with the flags chapters add");
    int count = 3;
    std::string mode = "fast";
    std::string plot;
    bool verbose = false;
    cli.add_int("--count", &count, -5, 5, "a number in a range that includes negatives");
    cli.add_output("--plot", &plot, "a file of its own");
    cli.add_string("--mode", &mode, "MODE", "one of two", {"fast", "slow"});
    cli.add_switch("--verbose", &verbose, "a switch");
    if (positionals) cli.allow_positionals("[cases FILE]", 2);

    raystep::Options options;
    try {
        if (!cli.parse(line.argc(), line.argv.data(), options)) return 0;  // --help
    } catch (const raystep::UsageError& e) {
        const std::string message = e.what();
        if (message.empty()) fail("empty message", "");
        if (message.find('\n') != std::string::npos || message.find('\r') != std::string::npos)
            fail("message is more than one line", message);
        if (message.size() > 2 * raystep::kMaxEchoed + 200) fail("message too long", message);
        return 0;
    }
    // Anything else thrown escapes and libFuzzer reports it as a crash.
    if (options.width < 1 || options.width > raystep::kMaxSide || options.height < 1 ||
        options.height > raystep::kMaxSide ||
        std::int64_t{options.width} * options.height > raystep::kMaxPixels)
        fail("size out of limits", std::to_string(options.width) + "x" + std::to_string(options.height));
    if (options.frames < 1 || options.frames > raystep::kMaxFrames)
        fail("frames out of limits", std::to_string(options.frames));
    if (options.out.empty()) fail("empty --out", "");
    for (const raystep::NamedOutput& o : options.outputs)
        if (o.path.empty() || o.path == "-" || o.path == "--") fail("an output flag without a file's name", o.role);
    if (!plot.empty() && (options.outputs.empty() || options.outputs.back().path != plot))
        fail("--plot given but not recorded", plot);
    if (count < -5 || count > 5) fail("--count out of range", std::to_string(count));
    if (mode != "fast" && mode != "slow") fail("--mode not a choice", mode);
    if (!positionals && !options.positionals.empty()) fail("positional accepted", options.positionals[0]);
    if (options.positionals.size() > 2) fail("too many positionals", "");
    for (const std::string& p : options.positionals)
        if (p.size() >= 2 && p[0] == '-') fail("an option taken as a positional", p);
    return 0;
}
