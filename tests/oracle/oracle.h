// The double/float oracle of mfp's algorithm: include this one header.
// lockstep.h (which also needs tools/trace on the include path) replays a
// golden trace through it and the library in lockstep, for
// tests/test_accuracy.cpp and for benchmarks on recorded input.
#pragma once

#include "character.h"
#include "compare.h"
#include "convert.h"
