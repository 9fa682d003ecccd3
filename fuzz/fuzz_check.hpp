#pragma once
// Helpers shared by the fuzz targets: a violated expectation aborts, which libFuzzer reports as a
// crash and saves the input.

#include <cstdio>
#include <cstdlib>

#define SPINDLE_FUZZ_EXPECT(cond)                                                         \
  do {                                                                                    \
    if (!(cond)) {                                                                        \
      std::fprintf(stderr, "%s:%d: expectation failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                       \
    }                                                                                     \
  } while (0)
