#pragma once
// Minimal logging to stderr with the elapsed wall time, and a stopwatch.
#include <chrono>
#include <string>

namespace oxfric {

enum class LogLevel { quiet = 0, info = 1, debug = 2 };
void set_log_level(LogLevel level);
LogLevel log_level();
void log_info(const std::string& msg);
void log_warn(const std::string& msg);  // always printed
void log_debug(const std::string& msg);

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void reset() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace oxfric
