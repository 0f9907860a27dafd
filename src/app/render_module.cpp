#include "app/render_module.hpp"

#include <filesystem>
#include <string>
#include <system_error>

#ifndef FLEET_GL_MODULE_INSTALL_DIR
#define FLEET_GL_MODULE_INSTALL_DIR "../lib/fleet"  // relative to the executable's directory
#endif

namespace fleet::app {

std::unique_ptr<FrameSink> openFrames(const Simulation& sim, const FrameOptions& options) {
  namespace fs = std::filesystem;
  FrameModuleSearch search;
  search.withoutFrames = "run with --no-frames";
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)  // no /proc: the dynamic linker's search path
    search.dirs = {exe.parent_path().string(),
                   (exe.parent_path() / FLEET_GL_MODULE_INSTALL_DIR).string()};
  return openFrameModule(sim, options, search);
}

}  // namespace fleet::app
