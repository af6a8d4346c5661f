// The command line every chapter shares (--size, --out, --frames, --json, --quiet, --help),
// plus the flags a chapter adds. Parsing is strict: a value must be all number, in range;
// anything else is a UsageError naming the flag, which common/shell/program.hpp turns into one
// line on stderr and exit code 2. Parsing looks at no file: where the outputs lead is checked
// once the chapter knows what its mode writes (check_outputs, common/shell/publish.hpp).
// Introduced in chapter 01.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <functional>
#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/shell/errors.hpp"
#include "common/shell/output_path.hpp"

namespace raystep {

// Past these a render would not fit a reasonable machine's memory (the direction table alone
// is 12 bytes a pixel); the limits are stated in --help and docs/robustness.md.
inline constexpr int kMaxSide = 16384;
inline constexpr std::int64_t kMaxPixels = std::int64_t{1} << 26;  // 67 Mpixel, 8192 x 8192
inline constexpr int kMaxFrames = 100000;

struct Output;  // what check_outputs finds (common/shell/atomic_file.hpp, publish.hpp)

struct Options {
    int width = 640;
    int height = 480;
    std::string out;  // the image; default "<chapter>.png" in the current folder
    int frames = 1;
    std::string json;  // empty: no JSON
    bool quiet = false;
    std::vector<std::string> positionals;
    std::vector<NamedOutput> outputs;  // the output flags given (--json, a chapter's --plot)
    std::shared_ptr<std::vector<Output>> plan;  // set by check_outputs, written by publish
};

// A whole decimal integer in [min, max], nothing else (no sign games, no trailing junk).
inline int parse_int(std::string_view flag, std::string_view text, int min, int max)
{
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    const bool all_digits_used = !text.empty() && end == text.data() + text.size();
    if (!all_digits_used || (error != std::errc() && error != std::errc::result_out_of_range))
        throw UsageError(std::string(flag) + ": expected a whole number, got '" +
                         printable(text) + "'");
    // A number too big for an int is out of range too, not "not a number".
    if (error == std::errc::result_out_of_range || value < min || value > max)
        throw UsageError(std::string(flag) + ": " + printable(text) + " is out of range (" +
                         std::to_string(min) + " to " + std::to_string(max) + ")");
    return value;
}

// "640x480" -> width 640, height 480, each side 1..kMaxSide and at most kMaxPixels in all.
inline void parse_size(std::string_view text, int& width, int& height)
{
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos)
        throw UsageError("--size: expected WxH (e.g. 640x480), got '" + printable(text) + "'");
    const std::string flag = "--size";
    try {
        width = parse_int(flag, text.substr(0, x), 1, kMaxSide);
        height = parse_int(flag, text.substr(x + 1), 1, kMaxSide);
    } catch (const UsageError&) {
        throw UsageError("--size: expected WxH with each side 1 to " + std::to_string(kMaxSide) +
                         ", got '" + printable(text) + "'");
    }
    if (std::int64_t{width} * height > kMaxPixels)
        throw UsageError("--size: " + printable(text) + " is more than " +
                         std::to_string(kMaxPixels) + " pixels");
}

class CommandLine {
public:
    CommandLine(std::string program, std::string summary)
        : program_(std::move(program)), summary_(std::move(summary))
    {
    }

    void add_int(std::string name, int* target, int min, int max, std::string help)
    {
        add(std::move(name), "N", std::move(help),
            [=](const std::string& flag, std::string_view v) { *target = parse_int(flag, v, min, max); });
    }

    // A string flag; with `choices`, the value must be one of them.
    void add_string(std::string name, std::string* target, std::string metavar, std::string help,
                    std::vector<std::string> choices = {})
    {
        add(std::move(name), std::move(metavar), std::move(help),
            [target, choices = std::move(choices)](const std::string& flag, std::string_view v) {
                if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end()) {
                    std::string list;
                    for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
                    throw UsageError(flag + ": '" + printable(v) + "' is not one of " + list);
                }
                if (v.empty()) throw UsageError(flag + ": empty value");
                *target = std::string(v);
            });
    }

    // A flag naming a file the run also writes ("--plot PATH"): checked with --out and --json.
    void add_output(std::string name, std::string* target, std::string help)
    {
        add(std::move(name), "PATH", std::move(help),
            [target](const std::string& flag, std::string_view v) { *target = output_path(flag, v); });
        flags_.back().output = target;
    }

    // A flag without a value: it sets *target.
    void add_switch(std::string name, bool* target, std::string help)
    {
        add(std::move(name), "", std::move(help), [target](const std::string&, std::string_view) { *target = true; });
    }

    // Words that are not flags (e.g. chapter 03's "cases FILE"); without this they are errors.
    void allow_positionals(std::string usage, std::size_t max_count)
    {
        positional_usage_ = std::move(usage);
        max_positionals_ = max_count;
    }

    // Fills `options`. Returns false when --help was given (the usage is then on stdout).
    bool parse(int argc, char** argv, Options& options)
    {
        add_standard(options);
        for (int i = 1; i < argc; ++i) {
            std::string_view arg = argv[i];
            if (arg == "--help" || arg == "-h") {
                std::cout << usage();
                return false;
            }
            if (arg.rfind("--help=", 0) == 0) throw UsageError("--help takes no value");
            // "-x" is a mistyped option, never a positional; a lone "-" may name stdin.
            if (arg.size() >= 2 && arg[0] == '-' && arg[1] != '-')
                throw UsageError("unknown option '" + printable(arg) + "' (see --help)");
            if (!is_option_like(arg)) {
                if (options.positionals.size() >= max_positionals_)
                    throw UsageError("unexpected argument '" + printable(arg) + "' (see --help)");
                options.positionals.emplace_back(arg);
                continue;
            }
            const std::size_t eq = arg.find('=');
            const std::string_view name = arg.substr(0, eq);
            const auto flag = std::find_if(flags_.begin(), flags_.end(), [&](const Flag& f) { return f.name == name; });
            if (flag == flags_.end()) throw UsageError("unknown option '" + printable(name) + "' (see --help)");
            std::string_view value = eq == std::string_view::npos ? "" : arg.substr(eq + 1);
            if (flag->metavar.empty() && eq != std::string_view::npos) throw UsageError(flag->name + " takes no value");
            // "--out --quiet" forgot the path: the next word is an option, not a value.
            // (Negative numbers start with a single "-" and still reach the range check.)
            if (!flag->metavar.empty() && eq == std::string_view::npos) {
                if (i + 1 >= argc || is_option_like(argv[i + 1]))
                    throw UsageError(flag->name + ": missing value (expected " + flag->metavar + ")");
                value = argv[++i];
            }
            flag->apply(flag->name, value);
            given_.push_back(flag->name);
        }
        if (options.out.empty()) options.out = program_ + ".png";
        for (const Flag& f : flags_)
            if (f.output != nullptr && !f.output->empty()) options.outputs.push_back({f.name, *f.output});
        return true;
    }

    // Whether `name` ("--json") was on the command line (a default does not count).
    bool given(std::string_view name) const { return std::find(given_.begin(), given_.end(), name) != given_.end(); }

    // For a mode that does not use some flags (a mode that writes no files has no use for
    // --out): throws UsageError naming the first of `flags` that was given, rather than
    // accept it and silently do nothing with it.
    void refuse_in_mode(const std::string& mode, const std::vector<std::string>& flags) const
    {
        for (const std::string& flag : flags)
            if (given(flag)) throw UsageError(flag + std::string(": not used in ").append(mode).append(" mode"));
    }

    // The flags with values, then the switches, then --help.
    std::string usage() const
    {
        std::string s = "usage: " + program_ + " [options]";
        if (!positional_usage_.empty()) s += " " + positional_usage_;
        s += "\n" + summary_ + "\n\noptions:\n";
        for (const bool switches : {false, true})
            for (const Flag& f : flags_)
                if (f.metavar.empty() == switches) s += line(f.name + (switches ? "" : " " + f.metavar), f.help);
        return s + line("--help", "print this help and exit");
    }

private:
    struct Flag {
        std::string name;
        std::string metavar;  // empty: a switch
        std::string help;
        std::function<void(const std::string&, std::string_view)> apply;
        const std::string* output = nullptr;  // an output flag's path
    };

    template <typename Apply>
    void add(std::string name, std::string metavar, std::string help, Apply apply)
    {
        flags_.push_back({std::move(name), std::move(metavar), std::move(help), std::move(apply)});
    }

    // The shared flags, first in the list (and so first in --help and in options.outputs).
    void add_standard(Options& o)
    {
        if (standard_added_) return;
        standard_added_ = true;
        std::vector<Flag> chapter_flags = std::move(flags_);
        flags_.clear();
        add("--size", "WxH",
            "image size (default 640x480; each side <= " + std::to_string(kMaxSide) + ", at most " +
                std::to_string(kMaxPixels) + " pixels)",
            [&o](const std::string&, std::string_view v) { parse_size(v, o.width, o.height); });
        add("--out", "PATH", "where to write the PNG (default " + program_ + ".png)",
            [&o](const std::string& flag, std::string_view v) { o.out = output_path(flag, v); });
        add("--frames", "N", "render N times, report the median and best time (default 1)",
            [&o](const std::string& flag, std::string_view v) { o.frames = parse_int(flag, v, 1, kMaxFrames); });
        add_output("--json", &o.json, "also write the report's figures as JSON to PATH");
        add_switch("--quiet", &o.quiet, "print nothing but errors");
        flags_.insert(flags_.end(), std::make_move_iterator(chapter_flags.begin()),
                      std::make_move_iterator(chapter_flags.end()));
    }

    // "--" too: "--out --" is a forgotten path, not a file named "--".
    static bool is_option_like(std::string_view word) { return word.size() >= 2 && word.substr(0, 2) == "--"; }

    // A path for --out, --json or an add_output flag. "-" is not stdout here (the report goes
    // there): a file of that name must be spelt ./- so that a typo does not make one.
    static std::string output_path(const std::string& flag, std::string_view v)
    {
        if (v.empty()) throw UsageError(flag + ": empty path");
        if (v == "-" || v == "--")
            throw UsageError(flag + ": '" + std::string(v) +
                             "' is not a file name here (for stdout give /dev/stdout; for a file "
                             "of that name, ./" + std::string(v) + ")");
        return std::string(v);
    }

    static std::string line(const std::string& left, const std::string& help)
    {
        std::string s = "  " + left;
        s += left.size() < 20 ? std::string(20 - left.size(), ' ') : std::string("\n") + std::string(22, ' ');
        return s + help + "\n";
    }

    std::string program_;
    std::string summary_;
    std::vector<Flag> flags_;
    std::string positional_usage_;
    std::size_t max_positionals_ = 0;
    bool standard_added_ = false;
    std::vector<std::string> given_;  // the flags and switches on the command line
};

}  // namespace raystep
