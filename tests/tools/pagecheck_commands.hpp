// pagecheck's --commands rule: every command a page shows runs from the repository's root as
// written, and every --flag it gives a chapter program is one that program's --help lists.
#pragma once

#include <filesystem>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "page_text.hpp"
#include "pagecheck_rules.hpp"

namespace pagecheck {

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
inline bool lists_flag(const std::string& help, const std::string& flag)
{
    for (std::size_t at = help.find(flag); at != std::string::npos; at = help.find(flag, at + 1)) {
        const std::size_t end = at + flag.size();
        if (end == help.size() || !(std::isalnum(static_cast<unsigned char>(help[end])) || help[end] == '-'))
            return true;
    }
    return false;
}

// Checks one command (a line of a code block, or an inline code span) at `where`.
inline void check_command(const std::string& where, const std::string& command, Programs& programs, Problems& problem)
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

inline void check_commands(const std::string& where, const std::vector<std::string>& lines, Programs& programs,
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

}  // namespace pagecheck
