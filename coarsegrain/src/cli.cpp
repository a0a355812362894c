#include "oxfric/coarsegrain/cli.hpp"

#include "oxfric/common/errors.hpp"

namespace oxfric::coarsegrain {
// Placeholder until the stage lands: refuses to run rather than pretend.
void add_command(CLI::App& app) {
  auto* sub = app.add_subcommand("coarsegrain", "(not built yet)");
  sub->callback([] { throw RunError("the 'coarsegrain' stage is not implemented yet"); });
}
}  // namespace oxfric::coarsegrain
