// Introduced in chapter 01.
#pragma once
#include "common/shell/a.hpp"
