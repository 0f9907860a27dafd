#include "fleet/views/frame_module_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace fleet {
namespace {

namespace fs = std::filesystem;

struct Module {
  FrameModuleEntry entry = nullptr;  // null: not usable, see problem
  std::string path;                  // where it was found
  std::string problem;
};

// the module's references to sim/, physics/, core/... resolve in the global scope: a shared
// object holding this code that was opened RTLD_LOCAL (Python's extension modules) is added to
// it. For an executable dladdr names argv[0], which RTLD_NOLOAD never matches: nothing happens
void makeHostGlobal() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&makeHostGlobal), &info) == 0 || info.dli_fname == nullptr)
    return;
  dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_GLOBAL);  // kept, as the module is
}

// opens the module (once per process)
const Module& module(const FrameModuleSearch& search) {
  static std::once_flag once;
  static Module found;
  std::call_once(once, [&search] {
    makeHostGlobal();
    std::string tried;
    for (const std::string& path : frameModuleCandidates(search)) {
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
                    " is missing or unusable (build it with the fleet target, set "
                    "FLEET_GL_MODULE, or " +
                    search.withoutFrames + "); tried:" + tried;
  });
  if (found.entry == nullptr) throw std::runtime_error(found.problem);
  return found;
}

}  // namespace

std::vector<std::string> frameModuleCandidates(const FrameModuleSearch& search) {
  if (const char* forced = std::getenv("FLEET_GL_MODULE"); forced != nullptr && *forced != '\0')
    return {forced};
  if (search.dirs.empty()) return {kFrameModuleFile};
  std::vector<std::string> files;
  for (const std::string& dir : search.dirs)
    files.push_back((fs::path(dir) / kFrameModuleFile).lexically_normal().string());
  return files;
}

std::unique_ptr<FrameSink> openFrameModule(const Simulation& sim, const FrameOptions& options,
                                           const FrameModuleSearch& search) {
  const Module& m = module(search);
  char error[512] = {};
  std::unique_ptr<FrameSink> sink(m.entry(FrameModuleAbi{}, sim, options, error, sizeof error));
  if (!sink)
    throw std::runtime_error("cannot render frames: " + m.path + " was " + error +
                             "; rebuild it with this fleet or set FLEET_GL_MODULE");
  return sink;
}

std::string directoryOfObject(const void* address) {
  Dl_info info{};
  if (dladdr(address, &info) == 0 || info.dli_fname == nullptr || *info.dli_fname == '\0')
    return "";
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::absolute(info.dli_fname, ec), ec);
  return ec ? "" : file.parent_path().string();
}

}  // namespace fleet
