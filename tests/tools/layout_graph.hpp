// layout_check's include graph (tests/tools/layout_check.cpp says what it checks): every
// project file under common/ and chapters/ with the quoted paths it includes, what a file
// reaches through them, and which kind of file each is (shell, tracer, a program's own).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace layout_check {

namespace fs = std::filesystem;
using Graph = std::map<std::string, std::vector<std::string>>;  // file -> what it includes

inline std::string read_file(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

inline std::vector<std::string> quoted_includes(const std::string& text)
{
    static const std::regex include(R"re(^\s*#\s*include\s+"([^"]+)")re");
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_search(line, m, include)) out.push_back(m[1]);
    }
    return out;
}

// Every project file under common/ and chapters/ with its quoted includes.
inline Graph read_graph(const fs::path& root)
{
    Graph graph;
    for (const char* top : {"common", "chapters"}) {
        for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
            const std::string ext = entry.path().extension().string();
            if (!entry.is_regular_file() || (ext != ".hpp" && ext != ".cpp")) continue;
            const std::string name = fs::relative(entry.path(), root).generic_string();
            graph[name] = quoted_includes(read_file(entry.path()));
        }
    }
    return graph;
}

// Everything `file` includes, directly or not; `via` records one path to each.
inline std::set<std::string> closure(const Graph& graph, const std::string& file,
                              std::map<std::string, std::string>* via = nullptr)
{
    std::set<std::string> seen;
    std::vector<std::string> stack{file};
    while (!stack.empty()) {
        const std::string f = stack.back();
        stack.pop_back();
        const auto it = graph.find(f);
        if (it == graph.end()) continue;
        for (const std::string& inc : it->second) {
            if (seen.insert(inc).second) {
                if (via) (*via)[inc] = f;
                stack.push_back(inc);
            }
        }
    }
    return seen;
}

inline bool ends_with(const std::string& s, const std::string& end)
{
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

inline bool in_common(const std::string& f) { return f.rfind("common/", 0) == 0; }
inline bool is_header(const std::string& f) { return in_common(f) && ends_with(f, ".hpp"); }
inline bool is_shell(const std::string& f) { return f.rfind("common/shell/", 0) == 0; }

// A source file of common/ (a library's, compiled once: the scene files') implements the
// header it includes first, and is linked into every program that reads that header.
inline bool is_library_source(const std::string& f) { return in_common(f) && ends_with(f, ".cpp"); }

// The library sources a program links because it reads `read`, and all they include: the
// code that runs behind the interfaces, which a reader of the chapter need not read.
inline std::set<std::string> linked(const Graph& graph, const std::set<std::string>& read)
{
    std::set<std::string> out;
    for (const auto& [file, includes] : graph) {
        if (!is_library_source(file) || includes.empty() || !read.count(includes.front())) continue;
        out.insert(file);
        for (const std::string& inc : closure(graph, file))
            if (!read.count(inc)) out.insert(inc);
    }
    return out;
}

// "chapters/05_shading/main.cpp" -> "05"
inline std::string chapter_of(const std::string& f)
{
    return f.rfind("chapters/", 0) == 0 ? f.substr(9, 2) : "";
}

// A program's own file in a chapter, which may use the shell: main.cpp, a lab, or a file in
// one of the chapter's subfolders ("chapters/NN_slug/SUB/file").
inline bool is_program_file(const std::string& f)
{
    const bool in_subfolder = std::count(f.begin(), f.end(), '/') >= 3;
    return ends_with(f, "/main.cpp") || ends_with(f, "_lab.hpp") || in_subfolder;
}

// Tracer code: every file of common/ but the shell's, and every chapter file but a program's.
inline bool is_tracer(const std::string& f)
{
    if (in_common(f)) return !is_shell(f);
    return !chapter_of(f).empty() && !is_program_file(f);
}

}  // namespace layout_check
