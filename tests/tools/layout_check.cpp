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
//    markers). A source file in common/ is a library's: it implements the header it includes
//    first, and a chapter that reads that header links it. Its code runs in the chapter's
//    program but is not read with it; the table counts it apart, and item 3 counts the headers
//    it includes as used by the chapter.
// 5. One form for a chapter's program: every chapters/NN_slug/main.cpp runs its work inside
//    run_program (one line and an exit code for every error), reads its flags with a
//    CommandLine, checks every output with check_outputs before the work, and writes them all
//    with publish, so that a reader who knows one chapter's main.cpp can read any other's.
//
// Includes are read as text: every project include is a quoted path from the repository root
// ("common/scene/scene.hpp"), so the quoted lines are the whole include graph.
#include <iostream>
#include <map>
#include <string>

#include "layout_graph.hpp"
#include "layout_tables.hpp"

using namespace layout_check;

namespace {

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

// The steps every chapter's main.cpp takes (item 5), each with the call that shows it.
int check_program_form(const fs::path& root, const Graph& graph)
{
    struct Step {
        const char *name, *call;
    };
    static const Step steps[] = {
        {"run_program", "run_program("}, {"CommandLine", "CommandLine "}, {"check_outputs", "check_outputs("},
        {"publish", "publish("}};
    int failures = 0;
    for (const auto& [file, includes] : graph) {
        if (chapter_of(file).empty() || !ends_with(file, "/main.cpp") ||
            std::count(file.begin(), file.end(), '/') != 2)
            continue;
        const std::string text = read_file(root / file);
        for (const Step& step : steps) {
            if (text.find(step.call) != std::string::npos) continue;
            std::cerr << "layout_check: " << file << ": not in the form of a chapter's program: it has no "
                      << step.name << '\n';
            ++failures;
        }
    }
    return failures;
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
        failures += check_program_form(root, graph);
        failures += sync_table(root / page, "headers", table(used), update);
        failures += sync_table(root / page, "closures", closures_table(root, graph), update, false);
        if (failures == 0)
            std::cout << "layout_check: " << used.size()
                      << " headers, layering, reading order, the programs' form and tables in order\n";
        return failures == 0 ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "layout_check: " << e.what() << '\n';
        return 2;
    }
}
