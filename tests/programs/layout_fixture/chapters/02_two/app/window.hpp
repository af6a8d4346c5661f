// A program's machinery, in a chapter's subfolder, which may use the shell.
#pragma once
#include "common/shell/a.hpp"
