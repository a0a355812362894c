#include "oxfric/sph/cli.hpp"

#include "oxfric/common/errors.hpp"

namespace oxfric::sph {
// Placeholder until the stage lands: refuses to run rather than pretend.
void add_command(CLI::App& app) {
  auto* sub = app.add_subcommand("sph", "(not built yet)");
  sub->callback([] { throw RunError("the 'sph' stage is not implemented yet"); });
}
}  // namespace oxfric::sph
