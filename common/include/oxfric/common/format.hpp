#pragma once
#include <cstdio>
#include <string>

namespace oxfric {

// Shortest-round-trip-ish text for a double (%.*g).
inline std::string format_number(double v, int significant = 10) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant, v);
  return buf;
}

// printf into a std::string.
template <typename... Args>
std::string strprintf(const char* fmt, Args... args) {
  int n = std::snprintf(nullptr, 0, fmt, args...);
  std::string s(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
  std::snprintf(s.data(), s.size() + 1, fmt, args...);
  return s;
}

}  // namespace oxfric
