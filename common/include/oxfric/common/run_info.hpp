#pragma once
// Provenance of one run: program version, command line, inputs with content
// hashes, start time and wall time. Every stage writes it into its output YAML.
#include <yaml-cpp/yaml.h>

#include <string>
#include <utility>
#include <vector>

#include "oxfric/common/log.hpp"

namespace oxfric {

struct RunInfo {
  std::string stage;
  std::string command_line;
  std::string started_utc;
  std::vector<std::pair<std::string, std::string>> inputs;  // role -> "path (hash)"
  std::vector<std::pair<std::string, std::string>> extra;   // free key/value facts
  Stopwatch clock;

  explicit RunInfo(std::string stage_name);
  void add_input(const std::string& role, const std::string& path);  // hashes the file, "path (hash)"
  void log_header() const;  // prints version, command line and inputs
  // Emits a 'run' map (version, git, command, inputs, host, started, wall_time_s).
  void emit(YAML::Emitter& out) const;
};

// An input as RunInfo records it, "PATH (HASH)", split into {PATH, HASH}; a text not in that
// form gives {text, ""}. The one reader of the form (the SPH folder check and the study's
// "is this output current" check both use it).
std::pair<std::string, std::string> split_recorded_input(const std::string& recorded);

// The process's command line, set once by main().
void set_command_line(int argc, char** argv);
const std::string& command_line();
std::string version_string();  // "oxfric 0.1.0 (git ...)"
const char* git_revision();    // `git describe --dirty` at build time (cmake/git_revision.cmake)
std::string utc_now_iso8601();

// Helpers for output YAML: key: {value: v, error: e, unit: u}
void emit_quantity(YAML::Emitter& out, const std::string& key, double value,
                   const std::string& unit);
void emit_quantity(YAML::Emitter& out, const std::string& key, double value, double error,
                   const std::string& unit);

}  // namespace oxfric
