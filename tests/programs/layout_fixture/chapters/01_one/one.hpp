// A chapter's tracer header that reaches forward, into chapter 02.
#pragma once
#include "chapters/02_two/two.hpp"
