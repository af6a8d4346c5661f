// The skeleton of every chapter's main(): parse the command line, run, and turn failures into
// one line on stderr and an exit code: 2 for bad input (UsageError), 1 for a file that
// cannot be written (IoError), for memory that ran out, or anything else that went wrong.
#pragma once

#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "common/shell/errors.hpp"

namespace raystep {

template <typename Body>
int run_program(const std::string& name, Body&& body)
{
    try {
        return body();
    } catch (const UsageError& e) {
        std::cerr << name << ": error: " << e.what() << '\n';
        return 2;
    } catch (const IoError& e) {
        std::cerr << name << ": error: " << e.what() << '\n';
        return 1;
    } catch (const std::bad_alloc&) {
        // A large --size on a small machine: say what ran out, not "std::bad_alloc".
        std::cerr << name << ": error: out of memory (try a smaller --size)\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << name << ": internal error: " << e.what() << '\n';
        return 1;
    }
}

}  // namespace raystep
