// page_text.hpp: how docsync and pagecheck read the book's pages and run the commands they
// print. A page is README.md or docs/*.md; its lines are prose, fenced code (``` ... ```),
// or HTML comments (the markers docsync reads, invisible on the rendered page).
#pragma once

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace page_text {

namespace fs = std::filesystem;

// Every command a page prints starts here: the path a reader at the repository's root types.
inline const std::string kBin = "build/release/bin/";

inline std::vector<std::string> read_lines(const fs::path& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

inline std::string trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return "";
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

// README.md, then docs/*.md in name order.
inline std::vector<fs::path> book_pages(const fs::path& root)
{
    std::vector<fs::path> pages;
    for (const auto& entry : fs::directory_iterator(root / "docs"))
        if (entry.path().extension() == ".md") pages.push_back(entry.path());
    std::sort(pages.begin(), pages.end());
    if (fs::exists(root / "README.md")) pages.insert(pages.begin(), root / "README.md");
    return pages;
}

enum class Kind { prose, fence, code, comment };

// What each line of a page is: a fence (a ``` line), code between fences, an HTML comment
// (a line inside <!-- ... -->), or prose.
inline std::vector<Kind> classify(const std::vector<std::string>& lines)
{
    std::vector<Kind> kinds;
    bool code = false, comment = false;
    for (const std::string& line : lines) {
        const std::string t = trim(line);
        if (!comment && t.rfind("```", 0) == 0) {
            kinds.push_back(Kind::fence);
            code = !code;
        } else if (code) {
            kinds.push_back(Kind::code);
        } else if (comment || t.rfind("<!--", 0) == 0) {
            kinds.push_back(Kind::comment);
            comment = t.find("-->") == std::string::npos;
        } else {
            kinds.push_back(Kind::prose);
        }
    }
    return kinds;
}

// The folder printed commands run in stands for the repository's root: it holds a link to
// each of the root's entries, so that a path in a command (chapters/03_.../examples.cases)
// means what it means to a reader at the root, while the files the command writes land here,
// not in the source tree. build/release/bin/ leads to the programs under test, wherever their
// build folder is.
inline void mirror_root(const fs::path& root, const fs::path& work, const fs::path& bin)
{
    fs::create_directories(work);
    for (const auto& entry : fs::directory_iterator(root)) {
        const fs::path link = work / entry.path().filename();
        if (entry.path().filename() == "build") continue;
        if (!fs::exists(fs::symlink_status(link))) fs::create_symlink(fs::absolute(entry.path()), link);
    }
    if (fs::is_symlink(work / "build")) fs::remove(work / "build");  // never write into a real build
    const fs::path programs = work / "build" / "release" / "bin";
    fs::create_directories(programs.parent_path());
    if (fs::exists(fs::symlink_status(programs))) fs::remove(programs);
    fs::create_directory_symlink(fs::absolute(bin), programs);
}

// What `command` prints on stdout, run through the shell in the mirror of the root.
inline std::vector<std::string> run_command(const fs::path& work, const std::string& command)
{
    const std::string shell = "cd '" + work.string() + "' && " + command;
    FILE* pipe = ::popen(shell.c_str(), "r");
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string text;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) text.append(buffer, n);
    if (::pclose(pipe) != 0) throw std::runtime_error("'" + command + "' failed");
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// The program a command runs ("02_closest_hit" for "build/release/bin/02_closest_hit ...", or
// for a loop "for s in ...; do build/release/bin/01_direction_table ...; done"), or "" when it
// runs none from build/release/bin/.
inline std::string program_of(const std::string& command)
{
    std::size_t at = command.find(kBin);
    while (at != std::string::npos && at > 0 && command[at - 1] != ' ') at = command.find(kBin, at + 1);
    if (at == std::string::npos) return "";
    const std::string rest = command.substr(at + kBin.size());
    return rest.substr(0, rest.find_first_of(" \t|;&"));
}

}  // namespace page_text
