// layout_check's tables for docs/00-introduction.md (tests/tools/layout_check.cpp says what
// they hold): which chapter introduces each header and whether its first comment says so, what
// each chapter's program reads, and the table in the page checked or rewritten.
#pragma once

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <string>

#include "layout_graph.hpp"

namespace layout_check {

// header -> the chapters that use it, in order: that read it, or link a library that does.
inline std::map<std::string, std::set<std::string>> users(const Graph& graph)
{
    std::map<std::string, std::set<std::string>> out;
    for (const auto& [file, includes] : graph)
        if (is_header(file)) out[file];
    for (const auto& [file, includes] : graph) {
        const std::string chapter = chapter_of(file);
        if (chapter.empty()) continue;
        const std::set<std::string> read = closure(graph, file);
        for (const std::set<std::string>& used : {read, linked(graph, read)})
            for (const std::string& inc : used)
                if (is_header(inc)) out[inc].insert(chapter);
    }
    return out;
}

// The first comment block of a header, lower-cased.
inline std::string first_comment(const std::string& text)
{
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line) && line.rfind("//", 0) == 0;) out += line + '\n';
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

inline std::string table(const std::map<std::string, std::set<std::string>>& used)
{
    std::string s = "| header | introduced in chapter | also used by chapters |\n|---|---|---|\n";
    for (const auto& [header, chapters] : used) {
        std::string rest;
        for (auto it = std::next(chapters.begin(), chapters.empty() ? 0 : 1); it != chapters.end(); ++it)
            rest += (rest.empty() ? "" : ", ") + *it;
        s += "| [" + header + "](../" + header + ") | " +
             (chapters.empty() ? std::string("none (tests only)") : *chapters.begin()) + " | " +
             (rest.empty() ? "-" : rest) + " |\n";
    }
    return s;
}

inline int check_first_comments(const fs::path& root, const std::map<std::string, std::set<std::string>>& used)
{
    int failures = 0;
    for (const auto& [header, chapters] : used) {
        if (chapters.empty()) continue;
        const std::string want = "chapter " + *chapters.begin();
        if (first_comment(read_file(root / header)).find(want) == std::string::npos) {
            std::cerr << "layout_check: " << header << ": its first comment should name "
                      << want << ", the first chapter that uses it\n";
            ++failures;
        }
    }
    return failures;
}

inline std::size_t line_count(const std::string& text)
{
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// The files and lines of a set, as "F, L".
inline std::string files_and_lines(const fs::path& root, const std::set<std::string>& files)
{
    std::size_t lines = 0;
    for (const std::string& f : files) lines += line_count(read_file(root / f));
    return std::to_string(files.size()) + ", " + std::to_string(lines);
}

// For each chapter: how many project files its main.cpp reads, directly or through others,
// and how many lines they hold; the shell's share of both; and the library sources it links
// behind the headers it reads.
inline std::string closures_table(const fs::path& root, const Graph& graph)
{
    std::string s = "| chapter | files | lines | of them the program shell's (files, lines) | "
                    "library code linked behind them (files, lines) |\n|---|---|---|---|---|\n";
    for (const auto& [file, includes] : graph) {
        if (!ends_with(file, "/main.cpp") || std::count(file.begin(), file.end(), '/') != 2) continue;
        std::set<std::string> read = closure(graph, file);
        read.insert(file);
        std::size_t lines = 0, shell_files = 0, shell_lines = 0;
        for (const std::string& f : read) {
            const std::size_t n = line_count(read_file(root / f));
            lines += n;
            if (is_shell(f)) {
                ++shell_files;
                shell_lines += n;
            }
        }
        const std::string folder = file.substr(9, file.size() - 9 - std::string("/main.cpp").size());
        const std::set<std::string> behind = linked(graph, read);
        s += "| " + folder + " | " + std::to_string(read.size()) + " | " + std::to_string(lines) + " | " +
             std::to_string(shell_files) + ", " + std::to_string(shell_lines) + " | " +
             (behind.empty() ? std::string("-") : files_and_lines(root, behind)) + " |\n";
    }
    return s;
}

// The text between "<!-- NAME -->" and "<!-- end NAME -->" in the page made `want`, or checked
// to be it. A page without the markers fails when `required`, else is left alone.
inline int sync_table(const fs::path& page, const std::string& name, const std::string& want, bool update,
               bool required = true)
{
    const std::string begin = "<!-- " + name + " -->\n", end = "<!-- end " + name + " -->";
    std::string text = read_file(page);
    const auto b = text.find(begin);
    const auto e = text.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b) {
        if (!required) return 0;
        std::cerr << "layout_check: " << page.string() << ": no " << begin << "..." << end << '\n';
        return 1;
    }
    const std::string have = text.substr(b + begin.size(), e - b - begin.size());
    if (have == want) return 0;
    if (!update) {
        std::cerr << "layout_check: the " << name << " table in " << page.string()
                  << " is out of date (cmake --build build/release --target docs)\n";
        return 1;
    }
    text.replace(b + begin.size(), e - b - begin.size(), want);
    std::ofstream(page, std::ios::binary) << text;
    return 0;
}

}  // namespace layout_check
