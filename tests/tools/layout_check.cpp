// layout_check: keeps the shape of common/ and chapters/ honest.
//
// 1. Layering: no header outside common/shell/ includes a common/shell/ header, directly or
//    through another header. The ray tracer must not depend on the program around it (the
//    command line, files, reports), so that a later chapter, a test or a window can use the
//    tracer without them. In chapters/ the same holds for every file but a program's own: its
//    main.cpp, its labs (experiments, timing tables, plots: files named *_lab.hpp), and the
//    files in a chapter's subfolders, where the machinery of its programs lives (chapter 10's
//    bench/, chapter 11's app/: the window and the headless runs).
// 2. Reading order: a chapter's file includes only common/ and chapters with smaller numbers
//    (or its own), so that the chapters can be read in their order.
// 3. Which chapter introduces what: a chapter uses a header when one of its files includes it,
//    directly or not; the chapter that introduces it is the first that uses it. Each header's
//    first comment must name that chapter ("chapter 05"), and the table between
//    "<!-- headers -->" and "<!-- end headers -->" in the page must be the table this tool
//    builds. --update rewrites the table instead.
// 4. What a learner reads: for each chapter, the project files its main.cpp includes, directly
//    or not, and their lines, as the table between "<!-- closures -->" and
//    "<!-- end closures -->" in the same page (the table is left alone if the page has no such
//    markers).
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

bool ends_with(const std::string& s, const std::string& end)
{
    return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// A program's own file in a chapter, which may use the shell: main.cpp, a lab, or a file in
// one of the chapter's subfolders ("chapters/NN_slug/SUB/file").
bool is_program_file(const std::string& f)
{
    const bool in_subfolder = std::count(f.begin(), f.end(), '/') >= 3;
    return ends_with(f, "/main.cpp") || ends_with(f, "_lab.hpp") || in_subfolder;
}

// Tracer code: every header of common/ but the shell's, and every chapter file but a program's.
bool is_tracer(const std::string& f)
{
    if (is_header(f)) return !is_shell(f);
    return !chapter_of(f).empty() && !is_program_file(f);
}

// One line per tracer file that reaches the shell, with the shortest chain of includes.
int check_layering(const Graph& graph)
{
    int failures = 0;
    for (const auto& [file, includes] : graph) {
        if (!is_tracer(file)) continue;
        std::map<std::string, std::string> via;
        std::string shortest;
        std::size_t shortest_length = 0;
        for (const std::string& inc : closure(graph, file, &via)) {
            if (!is_shell(inc)) continue;
            std::string chain = inc;
            std::size_t length = 1;
            for (std::string at = via[inc]; at != file; at = via[at], ++length) chain = at + " -> " + chain;
            if (shortest.empty() || length < shortest_length) {
                shortest = chain;
                shortest_length = length;
            }
        }
        if (shortest.empty()) continue;
        std::cerr << "layout_check: " << file << " includes the shell: " << file << " -> " << shortest << '\n';
        ++failures;
    }
    return failures;
}

int check_reading_order(const Graph& graph)
{
    int failures = 0;
    for (const auto& [file, includes] : graph) {
        const std::string chapter = chapter_of(file);
        if (chapter.empty()) continue;
        for (const std::string& inc : includes) {
            const std::string other = chapter_of(inc);
            if (other.empty() || other <= chapter) continue;
            std::cerr << "layout_check: " << file << " includes a later chapter: " << inc << '\n';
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

std::size_t line_count(const std::string& text)
{
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// For each chapter: how many project files its main.cpp reads, directly or through others,
// and how many lines they hold; the shell's share of both.
std::string closures_table(const fs::path& root, const Graph& graph)
{
    std::string s = "| chapter | files | lines | of them the program shell's (files, lines) |\n|---|---|---|---|\n";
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
        s += "| " + folder + " | " + std::to_string(read.size()) + " | " + std::to_string(lines) + " | " +
             std::to_string(shell_files) + ", " + std::to_string(shell_lines) + " |\n";
    }
    return s;
}

// The text between "<!-- NAME -->" and "<!-- end NAME -->" in the page made `want`, or checked
// to be it. A page without the markers fails when `required`, else is left alone.
int sync_table(const fs::path& page, const std::string& name, const std::string& want, bool update,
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
        failures += check_reading_order(graph);
        failures += check_first_comments(root, used);
        failures += sync_table(root / page, "headers", table(used), update);
        failures += sync_table(root / page, "closures", closures_table(root, graph), update, false);
        if (failures == 0)
            std::cout << "layout_check: " << used.size()
                      << " headers, layering, reading order and tables in order\n";
        return failures == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "layout_check: " << e.what() << '\n';
        return 2;
    }
}
