// The doctest runner, linked into each unit-test binary (tests/cmake/unit.cmake lists them).
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
