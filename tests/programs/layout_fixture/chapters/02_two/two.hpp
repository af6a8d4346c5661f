// A chapter's tracer header that includes the shell.
#pragma once
#include "common/shell/a.hpp"
