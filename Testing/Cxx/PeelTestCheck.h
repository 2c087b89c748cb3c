// The failure counter every PeelAway C++ test uses: Check() reports a failed
// expectation and counts it; Result() is the test's exit code.
#ifndef PeelTestCheck_h
#define PeelTestCheck_h

#include <cstdlib>
#include <iostream>
#include <string>

namespace peeltest
{
inline int& Failures()
{
  static int failures = 0;
  return failures;
}

inline void Check(bool condition, const std::string& what)
{
  if (!condition)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++Failures();
  }
}

inline int Result()
{
  return Failures() == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
}

#endif
