#pragma once
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace oxfric::coarsegrain {

// What 'oxfric coarsegrain' was asked to do (the command-line options).
struct Options {
  std::vector<std::string> k_files;  // probe.yaml or k presets, searched in order
  std::string system;                // one system description, or
  bool all = false;                  // every *.yaml in systems_dir
  std::string systems_dir = "data/systems";
  std::string materials_dir;         // empty: <folder of the system file>/../materials
  std::string out;                   // params.yaml (one system) or a folder (--all)
  std::string unit_factor = "codata";
};

// Runs the stage: reads and checks every input first, then writes. InputError on a bad
// input (nothing written), RunError if writing fails. Returns the files written.
std::vector<std::string> run(const Options& o);

// Registers the 'coarsegrain' subcommand on the oxfric command line.
void add_command(CLI::App& app);
}  // namespace oxfric::coarsegrain
