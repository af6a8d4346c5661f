// A tracer header, introduced in chapter 01, that reaches the shell through c.hpp.
#pragma once
#include "common/scene/c.hpp"
