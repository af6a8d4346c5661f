// A shell header, introduced in chapter 01.
#pragma once
