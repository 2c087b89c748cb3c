// Values and text for the API-sequence fuzzer: the special doubles every
// setter is given, a seeded draw, and the tokens a step line is made of.
#ifndef PeelApiFuzzValues_h
#define PeelApiFuzzValues_h

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace peelfuzz
{
/// A seeded draw; every choice of the generator goes through it.
struct Draw
{
  std::mt19937_64 Engine;
  explicit Draw(uint64_t seed)
    : Engine(seed)
  {
  }
  /// An int in [lo, hi].
  int Int(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(this->Engine); }
  bool Chance(double p) { return std::uniform_real_distribution<double>(0, 1)(this->Engine) < p; }
  double Real(double lo, double hi)
  {
    return std::uniform_real_distribution<double>(lo, hi)(this->Engine);
  }
  template <typename T, size_t N>
  const T& Pick(const T (&items)[N])
  {
    return items[this->Int(0, static_cast<int>(N) - 1)];
  }
};

/// The special values the setters are given.
inline double Special(Draw& draw)
{
  static const double values[] = { 0.0, 1e9, -1e9, 1e300, -1e300, 5e-324, DBL_MAX, -DBL_MAX,
    std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), 1.0, -1.0 };
  return draw.Pick(values);
}

/// A value for a setter: special one time in three, else in [lo, hi].
inline double Value(Draw& draw, double lo, double hi)
{
  return draw.Chance(1.0 / 3.0) ? Special(draw) : draw.Real(lo, hi);
}

/// A double as text that reads back to the same bits (nan, inf, -inf).
inline std::string Text(double v)
{
  if (std::isnan(v))
  {
    return "nan";
  }
  if (std::isinf(v))
  {
    return v > 0 ? "inf" : "-inf";
  }
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%.17g", v);
  return buffer;
}

/// Joins tokens into a step line.
inline std::string Line(std::initializer_list<std::string> tokens)
{
  std::string line;
  for (const std::string& t : tokens)
  {
    line += (line.empty() ? "" : " ") + t;
  }
  return line;
}

inline std::string I(int v)
{
  return std::to_string(v);
}
inline std::string D(double v)
{
  return Text(v);
}

/// A step line split into tokens; numbers read with strtod (nan and inf too).
struct Tokens
{
  std::vector<std::string> Items;
  explicit Tokens(const std::string& line)
  {
    std::istringstream in(line);
    std::string t;
    while (in >> t)
    {
      this->Items.push_back(t);
    }
  }
  size_t Size() const { return this->Items.size(); }
  const std::string& S(size_t i) const
  {
    static const std::string none;
    return i < this->Items.size() ? this->Items[i] : none;
  }
  double D(size_t i) const { return std::strtod(this->S(i).c_str(), nullptr); }
  int I(size_t i) const
  {
    const double v = this->D(i);
    return std::isfinite(v) && std::abs(v) < 2e9 ? static_cast<int>(v) : 0;
  }
};
}

#endif
