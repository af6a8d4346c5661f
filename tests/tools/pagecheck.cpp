// pagecheck: keeps the book's pages what a learner can finish (README.md and docs/*.md).
//
//   pagecheck --root DIR [--bin DIR] [--skip PAGE]... [--history] [--words N] [--commands]
//
// --history   no prose speaks of the code's history ("used to", "we tried", "an earlier
//             version", "before this change", "no longer" ...): a book says what is and why,
//             the commit log how it got there. A few exact sentences that use such words of
//             something else ("no longer unit length", of a vector) are allowed by name.
// --words N   prints the words of every page (prose, tables and code blocks; not the HTML
//             comments docsync reads) and fails when a chapter page (docs/NN-*.md) has more
//             than N: a page a learner reads in one sitting.
// --commands  every command a page shows runs from the repository's root as written: a
//             chapter program is named build/release/bin/NN_name, never by its bare name, the
//             name is a program (a chapter's, or a tool built beside them), and (with --bin)
//             every --flag is one its --help lists.
// --measured  a measured figure the prose quotes, written with the reports' "~" (~0.91 ms), is
//             one that a report printed on the same page shows after its "~", to the digits
//             quoted: the prose cannot cite a run the page does not show.
// --anchors   every link to a section (page.md#section, #section) names a heading of that
//             page, as GitHub makes anchors of headings. (docsync checks that the files exist.)
// Each problem is one line, PAGE:LINE: what; the exit code is 1 if there was any.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "page_text.hpp"
#include "pagecheck_commands.hpp"
#include "pagecheck_rules.hpp"

using namespace pagecheck;

int main(int argc, char** argv)
{
    fs::path root, bin;
    std::vector<std::string> skipped;
    bool history = false, commands = false, anchors = false, measured = false;
    int limit = 0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--root" && i + 1 < argc) root = argv[++i];
        else if (a == "--bin" && i + 1 < argc) bin = argv[++i];
        else if (a == "--skip" && i + 1 < argc) skipped.emplace_back(argv[++i]);
        else if (a == "--history") history = true;
        else if (a == "--commands") commands = true;
        else if (a == "--anchors") anchors = true;
        else if (a == "--measured") measured = true;
        else if (a == "--words" && i + 1 < argc) limit = std::stoi(argv[++i]);
        else {
            std::cerr << "usage: pagecheck --root DIR [--bin DIR] [--skip PAGE]... [--history] [--words N] [--commands] [--anchors] [--measured]\n";
            return 2;
        }
    }
    try {
        Problems problem;
        Programs programs{root, bin, {}};
        for (const fs::path& page : page_text::book_pages(root)) {
            const std::string where = fs::relative(page, root).string();
            if (std::find(skipped.begin(), skipped.end(), where) != skipped.end()) continue;
            const std::vector<std::string> lines = page_text::read_lines(page);
            if (history) check_history(where, lines, problem);
            if (commands) check_commands(where, lines, programs, problem);
            if (anchors) check_anchors(page, where, lines, problem);
            if (measured) check_measured(where, lines, problem);
            if (limit > 0) {
                const int words = count_words(lines);
                std::cout << where << ": " << words << " words\n";
                if (chapter_page(page) && words > limit)
                    problem(where, std::to_string(words) + " words, more than " + std::to_string(limit) +
                                       " for a page read in one sitting");
            }
        }
        if (problem.count) {
            std::cerr << "pagecheck: " << problem.count << " problem(s)\n";
            return 1;
        }
        std::cout << "pagecheck: the pages pass\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "pagecheck: " << e.what() << "\n";
        return 1;
    }
}
