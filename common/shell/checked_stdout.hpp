// stdout as a program's report needs it: every write checked, and the reason of the first
// that failed kept (a full disk behind `> file`, a closed stdout after `>&-`). The standard
// stream only remembers that something failed, and errno is long overwritten by the time
// the program asks. Installed by run_program (common/shell/program.hpp) for the whole run.
// On a terminal each line is written when it ends, as stdio would; elsewhere in blocks.
// When one of the run's outputs is stdout itself (--json /dev/stdout | jq), the report is
// not printed: stdout carries the file (g_report_muted, set by check_outputs).
// Introduced in chapter 01.
#pragma once

#include <unistd.h>

#include <atomic>
#include <cstddef>
#include <streambuf>

#include "common/shell/atomic_file.hpp"

namespace raystep {

inline std::atomic<bool> g_report_muted{false};

class CheckedStdout : public std::streambuf {
public:
    CheckedStdout() : line_by_line_(::isatty(STDOUT_FILENO) != 0) {}

    // 0, or the errno of the first write that failed.
    int error() const { return error_; }

protected:
    int_type overflow(int_type c) override
    {
        if (traits_type::eq_int_type(c, traits_type::eof()))
            return sync() == 0 ? traits_type::not_eof(c) : traits_type::eof();
        buffer_[used_++] = traits_type::to_char_type(c);
        const bool line_end = line_by_line_ && traits_type::to_char_type(c) == '\n';
        if ((used_ == sizeof buffer_ || line_end) && sync() != 0) return traits_type::eof();
        return c;
    }

    int sync() override
    {
        if (used_ > 0 && error_ == 0 && !g_report_muted.load())
            error_ = detail::write_all(STDOUT_FILENO, {buffer_, used_});
        used_ = 0;
        return error_ == 0 ? 0 : -1;
    }

private:
    char buffer_[1 << 15] = {};
    std::size_t used_ = 0;
    int error_ = 0;
    bool line_by_line_;
};

}  // namespace raystep
