// A program may use the shell.
#include "chapters/01_one/one.hpp"
#include "common/shell/a.hpp"
int main() { return 0; }
