#include "common/scene/b.hpp"
int main() { return 0; }
