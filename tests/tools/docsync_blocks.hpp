// docsync's blocks (tests/tools/docsync.cpp says how a page marks them): a source file's
// region as a page quotes it, a printed report compared with the page's copy (measured values
// and the packet width aside), and the bad-input table of docs/robustness.md.
#pragma once

#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "page_text.hpp"

namespace docsync {

namespace fs = std::filesystem;
using page_text::read_lines;
using page_text::trim;

// The region's lines, without the marker lines of any nested region, dedented.
inline std::vector<std::string> region(const fs::path& file, const std::string& name)
{
    const std::vector<std::string> lines = read_lines(file);
    std::vector<std::string> out;
    bool inside = false;
    int depth = 0;
    for (const std::string& line : lines) {
        const std::string t = trim(line);
        if (!inside) {
            if (t == "//! region " + name) inside = true;
            continue;
        }
        if (t.rfind("//! region ", 0) == 0) {
            ++depth;
            continue;
        }
        if (t == "//! endregion") {
            if (depth == 0) break;
            --depth;
            continue;
        }
        out.push_back(line);
    }
    if (!inside) throw std::runtime_error(file.string() + " has no region '" + name + "'");
    std::size_t indent = std::string::npos;
    for (const std::string& l : out)
        if (!trim(l).empty()) indent = std::min(indent, l.find_first_not_of(' '));
    for (std::string& l : out) l = l.size() >= indent ? l.substr(indent) : trim(l);
    return out;
}

// A printed line with its measured numbers (those after a "~") replaced, for comparison.
inline std::string mask_measured(const std::string& line)
{
    const auto tilde = line.find('~');
    if (tilde == std::string::npos) return line;
    static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
    return line.substr(0, tilde) + std::regex_replace(line.substr(tilde), number, "N");
}

inline bool same_output(const std::vector<std::string>& a, const std::vector<std::string>& b)
{
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (mask_measured(a[i]) != mask_measured(b[i])) return false;
    return true;
}

// The packet width a report names ("16 lanes": chapters 10 and 11), or "" if it names none.
inline std::string lanes_named(const std::vector<std::string>& lines)
{
    static const std::regex lanes(R"(\b(\d+) lanes\b)");
    std::smatch m;
    for (const std::string& line : lines)
        if (std::regex_search(line, m, lanes)) return m[1].str();
    return "";
}

// The same lines with every number masked, measured or not, and the spaces that align columns
// of other widths. A report taken with another packet width (a page made on an AVX-512 machine,
// checked on an AVX2 one) has other counts, but must still have the same lines and labels.
inline bool same_shape(const std::vector<std::string>& a, const std::vector<std::string>& b)
{
    if (a.size() != b.size()) return false;
    static const std::regex number(R"(\d[\d,.]*([eE][-+]?\d+)?)");
    static const std::regex spaces(R"( +)");
    const auto shape = [](const std::string& line) {
        return std::regex_replace(std::regex_replace(line, number, "N"), spaces, " ");
    };
    for (std::size_t i = 0; i < a.size(); ++i)
        if (shape(a[i]) != shape(b[i])) return false;
    return true;
}

// The Markdown table of tests/programs/bad_inputs.txt (its format is described in that file), with
// PROGRAM replaced by `program`.
// With `own_rows_only`, just the rows about that program (setup "only:PROGRAM").
inline std::vector<std::string> bad_input_table(const fs::path& file, const std::string& program,
                                         bool own_rows_only = false)
{
    std::vector<std::string> rows{"| what is tried | command | exit | the one line on stderr |",
                                  "|---|---|---|---|"};
    static const std::regex entry(R"(^([a-z_]+) \| ([^|]+) \| ([^ |]+) \| ([0-9]+) \| ([^|]+) \| (.+)$)");
    for (const std::string& line : read_lines(file)) {
        if (line.empty() || line[0] == '#') continue;
        std::smatch m;
        if (!std::regex_match(line, m, entry))
            throw std::runtime_error(file.string() + ": cannot read line: " + line);
        // A '|' inside a cell, even in a code span, ends the cell unless escaped.
        const auto cell = [](const std::string& text) { return std::regex_replace(text, std::regex("\\|"), "\\|"); };
        // Rows about one chapter (setup "only:CHAPTER") are in that chapter's table only.
        std::smatch only;
        const std::string setup = m[3].str();
        const bool for_one = std::regex_search(setup, only, std::regex("(^|,)only:([0-9a-z_]+)"));
        if ((for_one && only[2].str() != program) || (own_rows_only && !for_one)) continue;
        const std::string message = std::regex_replace(m[6].str(), std::regex("PROGRAM"), program);
        const std::string args = std::regex_replace(trim(m[5].str()), std::regex("PROGRAM"), program);
        rows.push_back("| " + cell(m[2].str()) + " | `" + cell(program + " " + args) + "` | " +
                       m[4].str() + " | `" + cell(message) + "` |");
    }
    return rows;
}

}  // namespace docsync
