#include "oxfric/common/run_info.hpp"

#include <unistd.h>

#include <ctime>

#include "oxfric/common/hash.hpp"
#include "oxfric/common/version.hpp"

namespace oxfric {

namespace {
std::string g_command_line;
}

void set_command_line(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i) g_command_line += ' ';
    g_command_line += argv[i];
  }
}
const std::string& command_line() { return g_command_line; }

std::string version_string() {
  return std::string("oxfric ") + OXFRIC_VERSION + " (git " + git_revision() + ")";
}

std::string utc_now_iso8601() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

RunInfo::RunInfo(std::string stage_name)
    : stage(std::move(stage_name)), command_line(oxfric::command_line()),
      started_utc(utc_now_iso8601()) {}

void RunInfo::add_input(const std::string& role, const std::string& path) {
  inputs.emplace_back(role, path + " (" + file_hash(path) + ")");
}

std::pair<std::string, std::string> split_recorded_input(const std::string& s) {
  const auto open = s.rfind(" (");
  if (open == std::string::npos || s.empty() || s.back() != ')') return {s, ""};
  return {s.substr(0, open), s.substr(open + 2, s.size() - open - 3)};
}

void RunInfo::log_header() const {
  log_info(version_string() + " " + stage);
  if (!command_line.empty()) log_info("command: " + command_line);
  for (const auto& [role, what] : inputs) log_info("input " + role + ": " + what);
}

void RunInfo::emit(YAML::Emitter& out) const {
  out << YAML::Key << "run" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "program" << YAML::Value << "oxfric";
  out << YAML::Key << "version" << YAML::Value << OXFRIC_VERSION;
  out << YAML::Key << "git" << YAML::Value << git_revision();
  out << YAML::Key << "stage" << YAML::Value << stage;
  out << YAML::Key << "command" << YAML::Value << command_line;
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  out << YAML::Key << "host" << YAML::Value << host;
  out << YAML::Key << "started_utc" << YAML::Value << started_utc;
  out << YAML::Key << "inputs" << YAML::Value << YAML::BeginMap;
  for (const auto& [role, what] : inputs) out << YAML::Key << role << YAML::Value << what;
  out << YAML::EndMap;
  for (const auto& [k, v] : extra) out << YAML::Key << k << YAML::Value << v;
  out << YAML::Key << "wall_time_s" << YAML::Value << clock.seconds();
  out << YAML::EndMap;
}

void emit_quantity(YAML::Emitter& out, const std::string& key, double value,
                   const std::string& unit) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "value" << YAML::Value << value;
  out << YAML::Key << "unit" << YAML::Value << unit;
  out << YAML::EndMap;
}

void emit_quantity(YAML::Emitter& out, const std::string& key, double value, double error,
                   const std::string& unit) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "value" << YAML::Value << value;
  out << YAML::Key << "error" << YAML::Value << error;
  out << YAML::Key << "unit" << YAML::Value << unit;
  out << YAML::EndMap;
}

}  // namespace oxfric
