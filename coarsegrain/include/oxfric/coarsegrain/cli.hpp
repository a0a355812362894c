#pragma once
#include <CLI/CLI.hpp>

namespace oxfric::coarsegrain {
// Registers the 'coarsegrain' subcommand on the oxfric command line.
void add_command(CLI::App& app);
}  // namespace oxfric::coarsegrain
