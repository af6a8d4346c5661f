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
#include <cctype>
#include <cmath>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "page_text.hpp"

namespace fs = std::filesystem;
using page_text::Kind;

namespace {

struct Phrase {
    const char* name;
    std::regex pattern;
};

// Ways a sentence tells the code's history. Each is tried on one paragraph of prose at a time,
// so a phrase broken across lines is still found.
const std::vector<Phrase>& history_phrases()
{
    const auto icase = std::regex::ECMAScript | std::regex::icase;
    static const std::vector<Phrase> phrases{
        {"used to", std::regex(R"(\bused to\b)", icase)},
        {"we tried / changed", std::regex(R"(\bwe (tried|changed|switched|removed|replaced|rewrote|fixed|excluded|added|dropped)\b)", icase)},
        {"was tried / rejected", std::regex(R"(\b(was|were) (tried|rejected|replaced|removed|dropped|changed|rewritten|fixed|split|moved|renamed)\b)", icase)},
        {"an earlier version", std::regex(R"(\b(earlier|previous|older|first|original) (version|implementation|build|kernel)s?\b)", icase)},
        {"the old code", std::regex(R"(\bthe old (code|scalar|margin|version|way|loop|look|kernel|table|form)\b)", icase)},
        {"before this change", std::regex(R"(\b(before|after|since) (this|the|that) (change|commit|fix|rewrite|work)\b)", icase)},
        {"builds before and after", std::regex(R"(\b(builds? (before|after)|before and after the)\b)", icase)},
        {"the two builds", std::regex(R"(\b(the two|two) builds\b)", icase)},
        {"swapped pairs", std::regex(R"(\bswapped (each run|pairs|runs)\b)", icase)},
        {"no longer", std::regex(R"(\bno longer\b)", icase)},
        {"now as opposed to before", std::regex(R"(\b(now (gone|uses|keeps|takes|works|fills|makes|computes|returns|writes|does|has|goes|escapes|moved?)|(it|this|which|that|they) now)\b)", icase)},
        {"it replaced", std::regex(R"(\b(it|this|which|that) replaced\b|\breplaced (a|an) )", icase)},
        {"became faster", std::regex(R"(\b(became|grew) (\d|faster|slower|about)|\bgot (faster|slower)|\bsped up\b)", icase)},
        {"taught us", std::regex(R"(\btaught us\b)", icase)},
        {"originally", std::regex(R"(\boriginally\b)", icase)},
        {"this session", std::regex(R"(\bthis (session|work)\b)", icase)},
        {"before, ...", std::regex(R"(\bBefore, )")},
        {"while it was written", std::regex(R"(\bwhile .{1,60} was written\b)", icase)},
        {"an issue number", std::regex(R"((^|[\s(])#\d+\b|\bissue \d+)", icase)},
    };
    return phrases;
}

// Sentences that use one of those words of something other than the code's past.
const std::set<std::string>& allowed_sentences()
{
    static const std::set<std::string> allowed{
        "Either way it is no longer \"free\".",
        "But `t` is then no longer a distance, and anything that treats it as one will be wrong, "
        "such as the distance to a light in a shadow test.",
    };
    return allowed;
}

struct Problems {
    int count = 0;
    void operator()(const std::string& where, const std::string& what)
    {
        std::cerr << where << ": " << what << "\n";
        ++count;
    }
};

// The sentence of `text` around position `at`: from after the previous ". " to the next one.
std::string sentence_at(const std::string& text, std::size_t at)
{
    std::size_t begin = 0;
    if (at > 0) {
        const std::size_t p = text.rfind(". ", at - 1);
        if (p != std::string::npos) begin = p + 2;
    }
    std::size_t end = text.find(". ", at);
    end = end == std::string::npos ? text.size() : end + 1;
    return page_text::trim(text.substr(begin, end - begin));
}

// "used to" of a thing's purpose ("is used to build") is not history.
bool of_purpose(const std::string& text, std::size_t at)
{
    static const std::regex before(R"(\b(is|are|be|been|being)\s+$)", std::regex::icase);
    return std::regex_search(text.substr(at > 12 ? at - 12 : 0, at > 12 ? 12 : at), before);
}

void check_history(const std::string& where, const std::vector<std::string>& lines, Problems& problem)
{
    const std::vector<Kind> kinds = page_text::classify(lines);
    for (std::size_t i = 0; i < lines.size();) {
        if (kinds[i] != Kind::prose || page_text::trim(lines[i]).empty()) {
            ++i;
            continue;
        }
        const std::size_t first = i;
        std::string paragraph;
        for (; i < lines.size() && kinds[i] == Kind::prose && !page_text::trim(lines[i]).empty(); ++i)
            paragraph += page_text::trim(lines[i]) + " ";
        for (const Phrase& phrase : history_phrases()) {
            for (auto it = std::sregex_iterator(paragraph.begin(), paragraph.end(), phrase.pattern);
                 it != std::sregex_iterator(); ++it) {
                const std::size_t at = static_cast<std::size_t>(it->position());
                if (std::string(phrase.name) == "used to" && of_purpose(paragraph, at)) continue;
                const std::string sentence = sentence_at(paragraph, at);
                if (allowed_sentences().count(sentence)) continue;
                problem(where + ":" + std::to_string(first + 1),
                        "speaks of the code's history (" + std::string(phrase.name) + "): " + sentence);
            }
        }
    }
}

int count_words(const std::vector<std::string>& lines)
{
    const std::vector<Kind> kinds = page_text::classify(lines);
    int words = 0;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (kinds[i] == Kind::comment || kinds[i] == Kind::fence) continue;
        std::istringstream in(lines[i]);
        for (std::string w; in >> w;) ++words;
    }
    return words;
}

bool chapter_page(const fs::path& page)
{
    static const std::regex chapter(R"(^\d\d-.*\.md$)");
    return page.parent_path().filename() == "docs" && std::regex_match(page.filename().string(), chapter);
}

struct Programs {
    fs::path root, bin;
    std::map<std::string, std::string> help;  // program -> its --help text

    // A chapter's program, or a tool of tests/tools/ built beside them (povray_compare).
    bool exists(const std::string& name) const
    {
        if (fs::is_directory(root / "chapters" / name)) return true;
        return fs::is_regular_file(root / "tests" / "tools" / (name + ".cpp")) && (bin.empty() || fs::exists(bin / name));
    }
    const std::string& help_of(const std::string& name)
    {
        auto it = help.find(name);
        if (it != help.end()) return it->second;
        std::string text;
        for (const std::string& l : page_text::run_command(bin, "./" + name + " --help")) text += l + "\n";
        return help[name] = text;
    }
};

// Whether a program's --help lists `flag` as a word of its own (not --frame in --frames).
bool lists_flag(const std::string& help, const std::string& flag)
{
    for (std::size_t at = help.find(flag); at != std::string::npos; at = help.find(flag, at + 1)) {
        const std::size_t end = at + flag.size();
        if (end == help.size() || !(std::isalnum(static_cast<unsigned char>(help[end])) || help[end] == '-'))
            return true;
    }
    return false;
}

// Checks one command (a line of a code block, or an inline code span) at `where`.
void check_command(const std::string& where, const std::string& command, Programs& programs, Problems& problem)
{
    static const std::regex bare(R"(^(\d\d_[a-z0-9_]+)\s+(-|cases\b))");  // a program with arguments
    static const std::regex named(R"(build/release/bin/([A-Za-z0-9_]+)([^|;&#]*))");
    static const std::regex flag(R"((^|\s)(--[a-z][a-z0-9-]*))");
    std::smatch m;
    std::string text = page_text::trim(command);
    if (text.rfind("$ ", 0) == 0) text = text.substr(2);
    if (std::regex_search(text, m, bare))
        problem(where, "'" + text + "' names " + m[1].str() + " bare: write " + page_text::kBin + m[1].str());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), named); it != std::sregex_iterator(); ++it) {
        const std::string name = (*it)[1];
        if (!programs.exists(name)) {
            problem(where, "'" + text + "': no chapter program " + name);
            continue;
        }
        if (programs.bin.empty()) continue;
        const std::string args = (*it)[2];
        for (auto f = std::sregex_iterator(args.begin(), args.end(), flag); f != std::sregex_iterator(); ++f)
            if (!lists_flag(programs.help_of(name), (*f)[2].str()))
                problem(where, "'" + text + "': " + name + " has no flag " + (*f)[2].str());
    }
}

void check_commands(const std::string& where, const std::vector<std::string>& lines, Programs& programs,
                    Problems& problem)
{
    const std::vector<Kind> kinds = page_text::classify(lines);
    static const std::regex span("`([^`]+)`");
    std::string language;
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::string at = where + ":" + std::to_string(i + 1);
        if (kinds[i] == Kind::fence) {
            language = page_text::trim(lines[i]).substr(3);
        } else if (kinds[i] == Kind::code) {
            if (language != "cpp") check_command(at, lines[i], programs, problem);
        } else if (kinds[i] == Kind::prose) {
            for (auto it = std::sregex_iterator(lines[i].begin(), lines[i].end(), span); it != std::sregex_iterator(); ++it)
                check_command(at, (*it)[1], programs, problem);
        }
    }
}

// The numbers of `text` after its first "~" (the reports' mark for a measured value).
std::vector<double> measured_numbers(const std::string& text)
{
    static const std::regex number(R"((\d[\d,]*\.?\d*))");
    std::vector<double> out;
    const std::size_t tilde = text.find('~');
    if (tilde == std::string::npos) return out;
    const std::string rest = text.substr(tilde);
    for (auto it = std::sregex_iterator(rest.begin(), rest.end(), number); it != std::sregex_iterator(); ++it) {
        std::string digits = (*it)[1];
        digits.erase(std::remove(digits.begin(), digits.end(), ','), digits.end());
        out.push_back(std::stod(digits));
    }
    return out;
}

void check_measured(const std::string& where, const std::vector<std::string>& lines, Problems& problem)
{
    const std::vector<Kind> kinds = page_text::classify(lines);
    std::vector<double> printed;
    for (std::size_t i = 0; i < lines.size(); ++i)
        if (kinds[i] == Kind::code)
            for (double v : measured_numbers(lines[i])) printed.push_back(v);
    static const std::regex quoted(R"(~ ?(\d[\d,]*(\.(\d+))?))");
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (kinds[i] != Kind::prose) continue;
        for (auto it = std::sregex_iterator(lines[i].begin(), lines[i].end(), quoted); it != std::sregex_iterator(); ++it) {
            std::string digits = (*it)[1];
            digits.erase(std::remove(digits.begin(), digits.end(), ','), digits.end());
            const double v = std::stod(digits), scale = std::pow(10.0, double((*it)[3].length()));
            const bool shown = std::any_of(printed.begin(), printed.end(), [&](double b) {
                return std::abs(std::round(b * scale) / scale - v) < 0.5 / scale / 1000.0;
            });
            if (!shown)
                problem(where + ":" + std::to_string(i + 1),
                        "quotes the measured " + (*it)[0].str() + ", which no report on the page prints");
        }
    }
}

// GitHub's anchor for a heading: lower case, spaces to hyphens, and every other character but
// letters, digits, '-' and '_' left out ("The seed's index: `x + (y<<9)`" -> "the-seeds-index-x--y9").
std::string anchor_of(const std::string& heading)
{
    std::string out;
    for (unsigned char c : heading) {
        if (std::isalnum(c) || c == '-' || c == '_') out += static_cast<char>(std::tolower(c));
        else if (c == ' ') out += '-';
    }
    return out;
}

std::set<std::string> anchors_of(const fs::path& page)
{
    const std::vector<std::string> lines = page_text::read_lines(page);
    const std::vector<Kind> kinds = page_text::classify(lines);
    std::set<std::string> anchors;
    static const std::regex heading(R"(^#+ +(.*?) *$)");
    for (std::size_t i = 0; i < lines.size(); ++i) {
        std::smatch m;
        if (kinds[i] == Kind::prose && std::regex_match(lines[i], m, heading)) anchors.insert(anchor_of(m[1]));
    }
    return anchors;
}

void check_anchors(const fs::path& page, const std::string& where, const std::vector<std::string>& lines,
                   Problems& problem)
{
    static const std::regex link(R"(\]\(([^)#\s]*)#([^)\s]+)\))");
    const std::vector<Kind> kinds = page_text::classify(lines);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        if (kinds[i] != Kind::prose) continue;
        for (auto it = std::sregex_iterator(lines[i].begin(), lines[i].end(), link); it != std::sregex_iterator(); ++it) {
            const std::string file = (*it)[1], section = (*it)[2];
            if (file.find("://") != std::string::npos) continue;
            const fs::path target = file.empty() ? page : page.parent_path() / file;
            if (!fs::exists(target) || target.extension() != ".md") continue;  // docsync's to report
            if (!anchors_of(target).count(section))
                problem(where + ":" + std::to_string(i + 1), "no heading '#" + section + "' in " + (file.empty() ? where : file));
        }
    }
}

}  // namespace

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
