// The command line every chapter shares (--size, --out, --frames, --json, --quiet, --help),
// plus the flags a chapter adds. Parsing is strict: a value must be all number, in range;
// anything else is a UsageError naming the flag, which common/shell/program.hpp turns into one
// line on stderr and exit code 2.
// Introduced in chapter 01.
#pragma once

#include <charconv>
#include <cstdint>
#include <functional>
#include <iostream>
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

struct Options {
    int width = 640;
    int height = 480;
    std::string out;  // the image; default "<chapter>.png" in the current folder
    int frames = 1;
    std::string json;  // empty: no JSON
    bool quiet = false;
    std::vector<std::string> positionals;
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
        flags_.push_back({std::move(name), "N", std::move(help),
                          [=](const std::string& flag, std::string_view v) {
                              *target = parse_int(flag, v, min, max);
                          }});
    }

    // A string flag; with `choices`, the value must be one of them.
    void add_string(std::string name, std::string* target, std::string metavar, std::string help,
                    std::vector<std::string> choices = {})
    {
        flags_.push_back({std::move(name), std::move(metavar), std::move(help),
                          [target, choices = std::move(choices)](const std::string& flag,
                                                                 std::string_view v) {
                              if (!choices.empty() && !contains(choices, v)) {
                                  std::string list;
                                  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
                                  throw UsageError(flag + ": '" + printable(v) +
                                                   "' is not one of " + list);
                              }
                              if (v.empty()) throw UsageError(flag + ": empty value");
                              *target = std::string(v);
                          }});
    }

    void add_switch(std::string name, bool* target, std::string help)
    {
        switches_.push_back({std::move(name), std::move(help), target});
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
                print_usage();
                return false;
            }
            if (arg.rfind("--help=", 0) == 0) throw UsageError("--help takes no value");
            // "-x" is a mistyped option, never a positional; a lone "-" may name stdin.
            if (arg.size() >= 2 && arg[0] == '-' && arg[1] != '-')
                throw UsageError("unknown option '" + printable(arg) + "' (see --help)");
            if (arg.size() < 2 || arg.substr(0, 2) != "--") {
                if (options.positionals.size() >= max_positionals_)
                    throw UsageError("unexpected argument '" + printable(arg) + "' (see --help)");
                options.positionals.emplace_back(arg);
                continue;
            }
            std::string_view name = arg;
            std::string_view value;
            bool has_value = false;
            if (const std::size_t eq = arg.find('='); eq != std::string_view::npos) {
                name = arg.substr(0, eq);
                value = arg.substr(eq + 1);
                has_value = true;
            }
            if (Switch* s = find_switch(name)) {
                if (has_value) throw UsageError(printable(name) + " takes no value");
                *s->target = true;
                given_.push_back(s->name);
                continue;
            }
            Flag* flag = find_flag(name);
            if (!flag) throw UsageError("unknown option '" + printable(name) + "' (see --help)");
            if (!has_value) {
                // "--out --quiet" forgot the path: the next word is an option, not a value.
                // (Negative numbers start with a single "-" and still reach the range check.)
                if (i + 1 >= argc || is_option_like(argv[i + 1]))
                    throw UsageError(flag->name + ": missing value (expected " + flag->metavar + ")");
                value = argv[++i];
            }
            flag->apply(flag->name, value);
            given_.push_back(flag->name);
        }
        if (options.out.empty()) options.out = program_ + ".png";
        // Before any work: a FIFO nobody reads, a folder, one file under two names.
        std::vector<NamedOutput> outputs{{"--out", options.out}};
        if (!options.json.empty()) outputs.push_back({"--json", options.json});
        resolve_outputs(outputs);
        return true;
    }

    // Whether `name` ("--json") was on the command line (a default does not count).
    bool given(std::string_view name) const
    {
        for (const std::string& g : given_)
            if (g == name) return true;
        return false;
    }

    // For a mode that does not use some flags (a mode that writes no files has no use for
    // --out): throws UsageError naming the first of `flags` that was given, rather than
    // accept it and silently do nothing with it.
    void refuse_in_mode(const std::string& mode, const std::vector<std::string>& flags) const
    {
        for (const std::string& flag : flags)
            if (given(flag)) throw UsageError(flag + std::string(": not used in ").append(mode).append(" mode"));
    }

    std::string usage() const
    {
        std::string s = "usage: " + program_ + " [options]";
        if (!positional_usage_.empty()) s += " " + positional_usage_;
        s += "\n" + summary_ + "\n\noptions:\n";
        for (const Flag& f : flags_) s += line(f.name + " " + f.metavar, f.help);
        for (const Switch& w : switches_) s += line(w.name, w.help);
        s += line("--help", "print this help and exit");
        return s;
    }

private:
    struct Flag {
        std::string name;
        std::string metavar;
        std::string help;
        std::function<void(const std::string&, std::string_view)> apply;
    };
    struct Switch {
        std::string name;
        std::string help;
        bool* target;
    };

    void add_standard(Options& o)
    {
        if (standard_added_) return;
        standard_added_ = true;
        flags_.insert(flags_.begin(),
            {{"--size", "WxH", "image size (default 640x480; each side <= " +
                                   std::to_string(kMaxSide) + ", at most " +
                                   std::to_string(kMaxPixels) + " pixels)",
              [&o](const std::string&, std::string_view v) { parse_size(v, o.width, o.height); }},
             {"--out", "PATH", "where to write the PNG (default " + program_ + ".png)",
              [&o](const std::string& flag, std::string_view v) { o.out = output_path(flag, v); }},
             {"--frames", "N", "render N times, report the median and best time (default 1)",
              [&o](const std::string& flag, std::string_view v) {
                  o.frames = parse_int(flag, v, 1, kMaxFrames);
              }},
             {"--json", "PATH", "also write the report's figures as JSON to PATH",
              [&o](const std::string& flag, std::string_view v) { o.json = output_path(flag, v); }}});
        switches_.insert(switches_.begin(), {"--quiet", "print nothing but errors", &o.quiet});
    }

    // "--" too: "--out --" is a forgotten path, not a file named "--".
    static bool is_option_like(std::string_view word)
    {
        return word.size() >= 2 && word.substr(0, 2) == "--";
    }

    // A path for --out or --json. "-" is not stdout here (the report goes there): a file of
    // that name must be spelt ./- so that a typo does not make one.
    static std::string output_path(const std::string& flag, std::string_view v)
    {
        if (v.empty()) throw UsageError(flag + ": empty path");
        if (v == "-" || v == "--")
            throw UsageError(flag + ": '" + std::string(v) +
                             "' is not a file name here (for stdout give /dev/stdout; for a file "
                             "of that name, ./" + std::string(v) + ")");
        return std::string(v);
    }

    static bool contains(const std::vector<std::string>& list, std::string_view v)
    {
        for (const auto& s : list)
            if (s == v) return true;
        return false;
    }

    Flag* find_flag(std::string_view name)
    {
        for (Flag& f : flags_)
            if (f.name == name) return &f;
        return nullptr;
    }

    Switch* find_switch(std::string_view name)
    {
        for (Switch& s : switches_)
            if (s.name == name) return &s;
        return nullptr;
    }

    static std::string line(const std::string& left, const std::string& help)
    {
        std::string s = "  " + left;
        s += left.size() < 20 ? std::string(20 - left.size(), ' ') : std::string("\n") + std::string(22, ' ');
        return s + help + "\n";
    }

    void print_usage() const { std::cout << usage(); }

    std::string program_;
    std::string summary_;
    std::vector<Flag> flags_;
    std::vector<Switch> switches_;
    std::string positional_usage_;
    std::size_t max_positionals_ = 0;
    bool standard_added_ = false;
    std::vector<std::string> given_;  // the flags and switches on the command line
};

}  // namespace raystep
