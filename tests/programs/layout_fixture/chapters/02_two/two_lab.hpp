// A lab, which may use the shell.
#pragma once
#include "common/shell/a.hpp"
