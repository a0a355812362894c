#include "oxfric/probe/cli.hpp"

#include "oxfric/common/errors.hpp"

namespace oxfric::probe {
// Placeholder until the stage lands: refuses to run rather than pretend.
void add_command(CLI::App& app) {
  auto* sub = app.add_subcommand("probe", "(not built yet)");
  sub->callback([] { throw RunError("the 'probe' stage is not implemented yet"); });
}
}  // namespace oxfric::probe
