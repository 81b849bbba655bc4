#pragma once
// Helpers shared by the CLI (apps/) and the benchmarks (bench/): parsing a number
// given on the command line, and fixed-point text. Header-only, no library code.
#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <system_error>

namespace sdmesh::tools {

/// Bad usage or bad input noticed by a front-end (exit code 2 in the CLI).
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The whole of text as a number of type T (std::from_chars: no sign on unsigned
/// types, no blanks, "nan" and "inf" accepted for floating point), or UsageError
/// naming the option ("--" + option).
template <class T>
T parse_number(const std::string& option, const std::string& text) {
  T value{};
  const char* first = text.data();
  const char* last = first + text.size();
  const auto [end, ec] = std::from_chars(first, last, value);
  if (text.empty() || ec != std::errc() || end != last)
    throw UsageError("option '--" + option + "' needs a number, got '" + text + "'");
  return value;
}

/// value with `decimals` digits after the point ("%.*f").
inline std::string fixed(double value, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

}  // namespace sdmesh::tools
