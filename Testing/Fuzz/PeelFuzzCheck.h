// The property check of PeelAway's fuzz targets: a failed one is reported
// like a crash (abort), so that libFuzzer keeps the input.
#ifndef PeelFuzzCheck_h
#define PeelFuzzCheck_h

#include <cstdio>
#include <cstdlib>

#define PEEL_FUZZ_CHECK(cond)                                                                      \
  do                                                                                               \
  {                                                                                                \
    if (!(cond))                                                                                   \
    {                                                                                              \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);                \
      std::abort();                                                                                \
    }                                                                                              \
  } while (false)

#endif
