// `fleet`: the command line. Bad input of any kind ends with a message and exit status 2.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "app/commands.hpp"
#include "fleet/core/diagnostic.hpp"

int main(int argc, char** argv) {
  using namespace fleet::app;
  CLI::App app{"Fleet: multi-robot planning with Stentz's D* and coordination diagrams", "fleet"};
  app.set_version_flag("--version", "fleet 0.1.0");
  app.require_subcommand(1);
  const Command commands[] = {addValidateCommand(app),   addPlanCommand(app),
                              addRunCommand(app),        addSweepCommand(app),
                              addSweepMergeCommand(app), addCheckScheduleCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "fleet: %s\n", e.what());
    if (app.get_subcommands().empty()) std::fprintf(stderr, "Run `fleet --help` for usage.\n");
    return kExitBadInput;
  }
  try {
    for (const Command& c : commands)
      if (c.cli->parsed()) return c.run();
  } catch (const fleet::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  } catch (const std::runtime_error& e) {  // an output could not be written
    std::fprintf(stderr, "fleet: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fleet: internal error: %s\n", e.what());
    return 1;
  }
  return kExitOk;
}
