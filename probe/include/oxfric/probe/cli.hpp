#pragma once
#include <CLI/CLI.hpp>

namespace oxfric::probe {
// Registers the 'probe' subcommand on the oxfric command line.
void add_command(CLI::App& app);
}  // namespace oxfric::probe
