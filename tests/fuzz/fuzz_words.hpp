// What the command-line fuzz targets share: the fuzzer's bytes as a command line. NUL bytes
// separate the words, after the first byte (which a target may read as a choice of its own);
// the program's name comes first, as in any argv.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

struct FuzzedCommandLine {
    std::vector<std::string> words;
    std::vector<char*> argv;  // into `words`, ending with a null pointer
    int argc() const { return static_cast<int>(words.size()); }
};

inline FuzzedCommandLine command_line_from(const std::uint8_t* data, std::size_t size,
                                           const std::string& program)
{
    FuzzedCommandLine line;
    line.words.push_back(program);
    std::string word;
    for (std::size_t i = 1; i < size; ++i) {
        if (data[i] == 0) {
            line.words.push_back(word);
            word.clear();
        } else {
            word += static_cast<char>(data[i]);
        }
    }
    line.words.push_back(word);
    for (std::string& w : line.words) line.argv.push_back(w.data());
    line.argv.push_back(nullptr);
    return line;
}

// --help prints the usage on stdout: not wanted thousands of times a second.
inline void silence_stdout()
{
    static const bool silenced = [] {
        std::cout.setstate(std::ios::failbit);
        return true;
    }();
    (void)silenced;
}
