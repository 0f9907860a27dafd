#include <cstdio>
#include <string>

#include "app/commands.hpp"
#include "app/world_files.hpp"

namespace fleet::app {

Command addValidateCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("validate", "Check a world file; print `ok` or the first error");
  auto path = std::make_shared<std::string>();
  cmd->add_option("world", *path, "World file (.yaml)")->required();
  return {cmd, [path] {
            loadWorldFile(*path);  // throws InputError: main prints it and exits 2
            std::printf("ok\n");
            return kExitOk;
          }};
}

}  // namespace fleet::app
