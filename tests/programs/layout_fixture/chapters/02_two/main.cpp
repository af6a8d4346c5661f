// Chapter 02's program.
#include "chapters/02_two/app/window.hpp"
#include "chapters/02_two/two_lab.hpp"
int main() { return 0; }
