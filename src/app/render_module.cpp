#include "app/render_module.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#ifndef FLEET_GL_MODULE_INSTALL_DIR
#define FLEET_GL_MODULE_INSTALL_DIR "../lib/fleet"  // relative to the executable's directory
#endif

namespace fleet::app {
namespace {

namespace fs = std::filesystem;

// where the module may be, in the order tried
std::vector<std::string> candidates() {
  if (const char* forced = std::getenv("FLEET_GL_MODULE"); forced != nullptr && *forced != '\0')
    return {forced};
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {kFrameModuleFile};  // no /proc: the dynamic linker's search path
  const fs::path dir = exe.parent_path();
  return {(dir / kFrameModuleFile).string(),
          (dir / FLEET_GL_MODULE_INSTALL_DIR / kFrameModuleFile).lexically_normal().string()};
}

struct Module {
  FrameModuleEntry entry = nullptr;  // null: not usable, see problem
  std::string path;                  // where it was found
  std::string problem;
};

// opens the module (once per process)
const Module& module() {
  static std::once_flag once;
  static Module found;
  std::call_once(once, [] {
    std::string tried;
    for (const std::string& path : candidates()) {
      std::error_code ec;
      if (path.find('/') != std::string::npos && !fs::exists(path, ec)) {
        tried += "\n  " + path + ": not found";
        continue;
      }
      // never closed: the FrameSinks' code lives in it. Lazy: OSMesa and libLLVM bind as they
      // would linked; the module itself is linked -z now, so a symbol it lacks fails here
      void* handle = dlopen(path.c_str(), RTLD_LAZY | RTLD_LOCAL);
      if (handle == nullptr) {
        const char* why = dlerror();
        tried += "\n  " + path + ": " + (why != nullptr ? why : "cannot be opened");
        continue;
      }
      void* symbol = dlsym(handle, kFrameModuleEntry);
      if (symbol == nullptr) {
        tried += "\n  " + path + ": no " + kFrameModuleEntry + " (not a fleet GL module)";
        continue;
      }
      found.entry = reinterpret_cast<FrameModuleEntry>(symbol);
      found.path = path;
      return;
    }
    found.problem = std::string("cannot render frames: the GL module ") + kFrameModuleFile +
                    " is missing or unusable (build it with the fleet target, set FLEET_GL_MODULE, "
                    "or run with --no-frames); tried:" +
                    tried;
  });
  if (found.entry == nullptr) throw std::runtime_error(found.problem);
  return found;
}

}  // namespace

std::unique_ptr<FrameSink> openFrames(const Simulation& sim, const FrameOptions& options) {
  const Module& m = module();
  char error[512] = {};
  std::unique_ptr<FrameSink> sink(m.entry(FrameModuleAbi{}, sim, options, error, sizeof error));
  if (!sink)
    throw std::runtime_error("cannot render frames: " + m.path + " was " + error +
                             "; rebuild it with this fleet or set FLEET_GL_MODULE");
  return sink;
}

}  // namespace fleet::app
