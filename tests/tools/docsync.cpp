// docsync: keeps the docs bound to the code and to what the programs print.
//
// In README.md and docs/*.md:
//   <!-- quote: common/shapes/sphere.hpp#intersect_geometric -->
//   ```cpp
//   ...the lines between "//! region intersect_geometric" and "//! endregion"...
//   ```
// and
//   <!-- output: build/release/bin/02_closest_hit --frames 5 -->
//   ```text
//   $ build/release/bin/02_closest_hit --frames 5
//   ...what that command prints, run at the repository's root as written...
//   ```
// and
//   <!-- bad-inputs: tests/programs/bad_inputs.txt 02_closest_hit -->
//   | what is tried | command | exit | the one line on stderr |
//   ...one row per line of the file (the list the bad-input tests run), up to a blank line...
// (rows about one chapter only, setup "only:CHAPTER", appear in that chapter's table; with
// "<!-- bad-inputs: FILE CHAPTER only -->", the table has those rows alone).
// --check fails (exit 1) when a quoted block differs from its region, when a printed block
// differs from what the program prints now (numbers after a "~", the report's mark for a
// measured time, are not compared), or when a relative link points to a missing file.
// --update rewrites the blocks instead; with --remeasure it rewrites every printed block, so
// that the measured figures of a page are all taken again, in one run, at a quiet moment
// (--page docs/NN-name.md, repeated, limits either to those pages).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "docsync_blocks.hpp"
#include "page_text.hpp"

using namespace docsync;

namespace {

struct Settings {
    bool update = false;
    bool remeasure = false;  // --update --remeasure: every printed block again, times and all
    fs::path root, bin, work;
    std::vector<std::string> skipped;  // programs not built here (--skip-program): their blocks stay
    std::vector<std::string> only;     // --page PAGE: these pages alone (relative to the root)
};

// Processes one Markdown file; returns the number of problems found (--check).
int process(const Settings& s, const fs::path& md)
{
    std::vector<std::string> lines = read_lines(md);
    std::vector<std::string> result;
    int problems = 0;
    static const std::regex quote_marker(R"(^<!-- quote: (\S+)#(\S+) -->$)");
    static const std::regex output_marker(R"(^<!-- output: (.+) -->$)");
    static const std::regex table_marker(R"(^<!-- bad-inputs: (\S+) (\S+)( only)? -->$)");
    static const std::regex link(R"(\]\(([^)#\s]+)(#[^)]*)?\))");
    const std::string where = fs::relative(md, s.root).string();

    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string& line = lines[i];
        result.push_back(line);
        for (auto it = std::sregex_iterator(line.begin(), line.end(), link); it != std::sregex_iterator(); ++it) {
            const std::string target = (*it)[1];
            if (target.find("://") != std::string::npos || target.rfind("mailto:", 0) == 0) continue;
            if (!fs::exists(md.parent_path() / target)) {
                std::cerr << where << ":" << i + 1 << ": link to missing file " << target << "\n";
                ++problems;
            }
        }
        std::smatch m;
        std::vector<std::string> wanted;
        std::string what;
        if (std::regex_match(line, m, table_marker)) {
            // A Markdown table is not fenced: it runs to the next blank line.
            wanted = bad_input_table(s.root / m[1].str(), m[2].str(), m[3].matched);
            std::size_t end = i + 1;
            while (end < lines.size() && !trim(lines[end]).empty()) ++end;
            const std::vector<std::string> present(lines.begin() + static_cast<long>(i) + 1,
                                                   lines.begin() + static_cast<long>(end));
            if (present != wanted && !s.update) {
                std::cerr << where << ":" << i + 1 << ": table of " << m[1].str()
                          << " is out of date (run: cmake --build --preset release --target docs)\n";
                ++problems;
            }
            const std::vector<std::string>& keep = s.update ? wanted : present;
            result.insert(result.end(), keep.begin(), keep.end());
            i = end - 1;
            continue;
        }
        // A marker and its block may be indented (inside a list item): the block's lines are
        // compared and written without that indentation.
        const std::string marker = trim(line);
        const std::string indent = line.substr(0, line.find_first_not_of(' '));
        if (std::regex_match(marker, m, quote_marker)) {
            what = "quote of " + m[1].str() + "#" + m[2].str();
            wanted = region(s.root / m[1].str(), m[2].str());
        } else if (std::regex_match(marker, m, output_marker)) {
            const std::string command = m[1].str();
            const std::string program = page_text::program_of(command);
            if (program.empty())
                throw std::runtime_error(where + ":" + std::to_string(i + 1) + ": '" + command +
                                         "' does not run from the repository's root as written: "
                                         "name the program " + page_text::kBin + "NAME");
            if (std::find(s.skipped.begin(), s.skipped.end(), program) != s.skipped.end()) continue;
            what = "output of '" + command + "'";
            // The block shows the command first, as a reader types it at the root.
            page_text::mirror_root(s.root, s.work, s.bin);
            wanted = page_text::run_command(s.work, command);
            wanted.insert(wanted.begin(), "$ " + command);
        } else {
            continue;
        }
        // The fenced block right after the marker.
        const auto fence = [&](std::size_t k) { return lines[k].rfind(indent + "```", 0) == 0; };
        if (i + 1 >= lines.size() || !fence(i + 1))
            throw std::runtime_error(where + ":" + std::to_string(i + 1) + ": " + what +
                                     " must be followed by a ``` block");
        std::size_t end = i + 2;
        while (end < lines.size() && !fence(end)) ++end;
        if (end >= lines.size())
            throw std::runtime_error(where + ":" + std::to_string(i + 2) + ": unclosed ``` block");
        std::vector<std::string> present;
        for (std::size_t k = i + 2; k < end; ++k)
            present.push_back(lines[k].rfind(indent, 0) == 0 ? lines[k].substr(indent.size()) : trim(lines[k]));
        const bool output = what.rfind("output", 0) == 0;
        const std::string recorded_lanes = output ? lanes_named(present) : "";
        if (!recorded_lanes.empty() && recorded_lanes != lanes_named(wanted)) {
            // Recorded with another packet width: only the shape can be checked, and an update
            // keeps the page's figures, which the page says were taken on its own machine.
            std::cout << where << ":" << i + 1 << ": " << what << " was recorded with " << recorded_lanes
                      << " lanes, this build has " << lanes_named(wanted)
                      << ": its lines and labels are checked, not its counts\n";
            if (!same_shape(present, wanted)) {
                std::cerr << where << ":" << i + 1 << ": " << what << " does not have the recorded lines and labels\n";
                ++problems;
            }
            for (std::size_t k = i + 1; k <= end; ++k) result.push_back(lines[k]);
            i = end;
            continue;
        }
        const bool same = output ? same_output(present, wanted) : present == wanted;
        if (!same && !s.update) {
            std::cerr << where << ":" << i + 1 << ": " << what << " is out of date "
                      << "(run: cmake --build --preset release --target docs)\n";
            ++problems;
        }
        result.push_back(lines[i + 1]);
        const std::vector<std::string>& keep = (s.update && (!same || (output && s.remeasure))) ? wanted : present;
        for (const std::string& l : keep) result.push_back(l.empty() ? l : indent + l);
        result.push_back(lines[end]);
        i = end;
    }
    if (s.update && result != lines) {
        std::ofstream out(md);
        for (const std::string& l : result) out << l << '\n';
        std::cout << "docsync: updated " << where << "\n";
    }
    return problems;
}

}  // namespace

int main(int argc, char** argv)
{
    Settings s;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--check") s.update = false;
        else if (a == "--update") s.update = true;
        else if (a == "--remeasure") s.remeasure = true;
        else if (a == "--root" && i + 1 < argc) s.root = argv[++i];
        else if (a == "--bin" && i + 1 < argc) s.bin = argv[++i];
        else if (a == "--work" && i + 1 < argc) s.work = argv[++i];
        else if (a == "--skip-program" && i + 1 < argc) s.skipped.emplace_back(argv[++i]);
        else if (a == "--page" && i + 1 < argc) s.only.emplace_back(argv[++i]);
        else {
            std::cerr << "usage: docsync --check|--update [--remeasure] --root DIR --bin DIR --work DIR "
                         "[--skip-program NAME]... [--page PAGE]...\n";
            return 2;
        }
    }
    try {
        const std::vector<fs::path> pages = page_text::book_pages(s.root);
        int problems = 0;
        for (const fs::path& page : pages)
            if (s.only.empty() || std::find(s.only.begin(), s.only.end(), fs::relative(page, s.root).string()) != s.only.end())
                problems += process(s, page);
        if (problems) {
            std::cerr << "docsync: " << problems << " problem(s)\n";
            return 1;
        }
        std::cout << "docsync: " << pages.size() << " pages " << (s.update ? "up to date" : "checked") << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "docsync: " << e.what() << "\n";
        return 1;
    }
}
