// layout_check: keeps the shape of common/ honest.
//
// 1. Layering: no header outside common/shell/ includes a common/shell/ header, directly or
//    through another header. The ray tracer must not depend on the program around it (the
//    command line, files, reports), so that a later chapter, a test or a window can use the
//    tracer without them.
// 2. Which chapter introduces what: a chapter uses a header when one of its files includes it,
//    directly or not; the chapter that introduces it is the first that uses it. Each header's
//    first comment must name that chapter ("chapter 05"), and the table between
//    "<!-- headers -->" and "<!-- end headers -->" in the page must be the table this tool
//    builds. --update rewrites the table instead.
//
// Includes are read as text: every project include is a quoted path from the repository root
// ("common/scene/scene.hpp"), so the quoted lines are the whole include graph.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

using Graph = std::map<std::string, std::vector<std::string>>;  // file -> what it includes

std::string read_file(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> quoted_includes(const std::string& text)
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
Graph read_graph(const fs::path& root)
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
std::set<std::string> closure(const Graph& graph, const std::string& file,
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

bool is_header(const std::string& f) { return f.rfind("common/", 0) == 0; }
bool is_shell(const std::string& f) { return f.rfind("common/shell/", 0) == 0; }

// "chapters/05_shading/main.cpp" -> "05"
std::string chapter_of(const std::string& f)
{
    return f.rfind("chapters/", 0) == 0 ? f.substr(9, 2) : "";
}

int check_layering(const Graph& graph)
{
    int failures = 0;
    for (const auto& [file, includes] : graph) {
        if (!is_header(file) || is_shell(file)) continue;
        std::map<std::string, std::string> via;
        for (const std::string& inc : closure(graph, file, &via)) {
            if (!is_shell(inc)) continue;
            std::string chain = inc;
            for (std::string at = via[inc]; at != file; at = via[at]) chain = at + " -> " + chain;
            std::cerr << "layout_check: " << file << " includes the shell: " << file << " -> "
                      << chain << '\n';
            ++failures;
        }
    }
    return failures;
}

// header -> the chapters that use it, in order
std::map<std::string, std::set<std::string>> users(const Graph& graph)
{
    std::map<std::string, std::set<std::string>> out;
    for (const auto& [file, includes] : graph)
        if (is_header(file)) out[file];
    for (const auto& [file, includes] : graph) {
        const std::string chapter = chapter_of(file);
        if (chapter.empty()) continue;
        for (const std::string& inc : closure(graph, file))
            if (is_header(inc)) out[inc].insert(chapter);
    }
    return out;
}

// The first comment block of a header, lower-cased.
std::string first_comment(const std::string& text)
{
    std::string out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line) && line.rfind("//", 0) == 0;) out += line + '\n';
    std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
    return out;
}

std::string table(const std::map<std::string, std::set<std::string>>& used)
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

int check_first_comments(const fs::path& root, const std::map<std::string, std::set<std::string>>& used)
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

int sync_table(const fs::path& page, const std::string& want, bool update)
{
    const std::string begin = "<!-- headers -->\n", end = "<!-- end headers -->";
    std::string text = read_file(page);
    const auto b = text.find(begin);
    const auto e = text.find(end);
    if (b == std::string::npos || e == std::string::npos || e < b) {
        std::cerr << "layout_check: " << page.string() << ": no " << begin << "..." << end << '\n';
        return 1;
    }
    const std::string have = text.substr(b + begin.size(), e - b - begin.size());
    if (have == want) return 0;
    if (!update) {
        std::cerr << "layout_check: the header table in " << page.string()
                  << " is out of date (cmake --build build/release --target docs)\n";
        return 1;
    }
    text.replace(b + begin.size(), e - b - begin.size(), want);
    std::ofstream(page, std::ios::binary) << text;
    return 0;
}

}  // namespace

int main(int argc, char** argv)
{
    try {
        fs::path root, page;
        bool update = false;
        for (int i = 1; i < argc; ++i) {
            const std::string a = argv[i];
            if (a == "--update") update = true;
            else if (a == "--check") update = false;
            else if (a == "--root" && i + 1 < argc) root = argv[++i];
            else if (a == "--page" && i + 1 < argc) page = argv[++i];
            else throw std::runtime_error("usage: layout_check --check|--update --root DIR --page FILE");
        }
        if (root.empty() || page.empty())
            throw std::runtime_error("usage: layout_check --check|--update --root DIR --page FILE");
        const Graph graph = read_graph(root);
        const auto used = users(graph);
        int failures = check_layering(graph);
        failures += check_first_comments(root, used);
        failures += sync_table(root / page, table(used), update);
        if (failures == 0) std::cout << "layout_check: " << used.size() << " headers, layering and table in order\n";
        return failures == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "layout_check: " << e.what() << '\n';
        return 2;
    }
}
