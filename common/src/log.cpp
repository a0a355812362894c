#include "oxfric/common/log.hpp"

#include <cstdio>

namespace oxfric {

namespace {
LogLevel g_level = LogLevel::info;
const Stopwatch& process_clock() {
  static Stopwatch clock;
  return clock;
}
void emit(const char* tag, const std::string& msg) {
  std::fprintf(stderr, "[%8.2fs] %s%s\n", process_clock().seconds(), tag, msg.c_str());
  std::fflush(stderr);
}
}  // namespace

void set_log_level(LogLevel level) {
  process_clock();
  g_level = level;
}
LogLevel log_level() { return g_level; }
void log_info(const std::string& msg) {
  if (g_level >= LogLevel::info) emit("", msg);
}
void log_warn(const std::string& msg) { emit("warning: ", msg); }
void log_debug(const std::string& msg) {
  if (g_level >= LogLevel::debug) emit("debug: ", msg);
}

}  // namespace oxfric
