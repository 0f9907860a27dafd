// Finding and opening the GL module (src/views/frame_module_loader.cpp): the files tried in
// order ($FLEET_GL_MODULE alone when set), the directory of a loaded object, and a missing
// module as one error that names every place tried and how to do without frames.

#include "fleet/views/frame_module_loader.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/shipped_world.hpp"

namespace fleet {
namespace {

using testing::shippedWorld;

// sets (or, with nullopt, unsets) FLEET_GL_MODULE for one test, restoring it after
class GlModuleVariable {
 public:
  explicit GlModuleVariable(const std::optional<std::string>& value) {
    if (const char* old = std::getenv("FLEET_GL_MODULE")) old_ = old;
    if (value)
      setenv("FLEET_GL_MODULE", value->c_str(), 1);
    else
      unsetenv("FLEET_GL_MODULE");
  }
  ~GlModuleVariable() {
    if (old_)
      setenv("FLEET_GL_MODULE", old_->c_str(), 1);
    else
      unsetenv("FLEET_GL_MODULE");
  }
  GlModuleVariable(const GlModuleVariable&) = delete;
  GlModuleVariable& operator=(const GlModuleVariable&) = delete;

 private:
  std::optional<std::string> old_;
};

void aFunctionOfThisExecutable() {}

TEST(FrameModuleLoader, CandidatesAreTheModuleInEachDirectoryInOrder) {
  const GlModuleVariable unset(std::nullopt);
  FrameModuleSearch search;
  search.dirs = {"/opt/fleet/bin/../lib/fleet", "build", "./a/./b/"};
  EXPECT_EQ(frameModuleCandidates(search),
            (std::vector<std::string>{"/opt/fleet/lib/fleet/libfleet_gl.so", "build/libfleet_gl.so",
                                      "a/b/libfleet_gl.so"}));
  search.dirs.clear();  // no directory: the bare name, for the dynamic linker's search path
  EXPECT_EQ(frameModuleCandidates(search), std::vector<std::string>{"libfleet_gl.so"});
}

TEST(FrameModuleLoader, TheVariableIsTriedAloneAndIgnoredWhenEmpty) {
  FrameModuleSearch search;
  search.dirs = {"/usr/lib/fleet"};
  {
    const GlModuleVariable forced(std::string("/elsewhere/custom_gl.so"));
    EXPECT_EQ(frameModuleCandidates(search), std::vector<std::string>{"/elsewhere/custom_gl.so"});
  }
  {
    const GlModuleVariable empty(std::string(""));
    EXPECT_EQ(frameModuleCandidates(search),
              std::vector<std::string>{"/usr/lib/fleet/libfleet_gl.so"});
  }
}

TEST(FrameModuleLoader, TheDirectoryOfAnObjectIsWhereItsFileIs) {
  const std::filesystem::path exe = std::filesystem::canonical("/proc/self/exe");
  EXPECT_EQ(directoryOfObject(reinterpret_cast<const void*>(&aFunctionOfThisExecutable)),
            exe.parent_path().string());
  // an address no object holds
  EXPECT_EQ(directoryOfObject(reinterpret_cast<const void*>(std::uintptr_t{16})), "");
}

TEST(FrameModuleLoader, AMissingModuleNamesEveryPlaceTriedAndIsRememberedForTheProcess) {
  const GlModuleVariable unset(std::nullopt);
  const std::string dir = ::testing::TempDir() + "frame_module_loader_none";
  std::filesystem::create_directories(dir);
  FrameModuleSearch search;
  search.dirs = {"/nonexistent/one", dir};
  search.withoutFrames = "pass --no-frames";
  const WorldSpec world = shippedWorld("crossing");
  const Simulation sim(world);
  FrameOptions options;
  options.dir = dir + "/frames";
  const std::string expected =
      "cannot render frames: the GL module libfleet_gl.so is missing or unusable (build it with "
      "the fleet target, set FLEET_GL_MODULE, or pass --no-frames); tried:\n"
      "  /nonexistent/one/libfleet_gl.so: not found\n"
      "  " +
      dir + "/libfleet_gl.so: not found";
  try {
    openFrameModule(sim, options, search);
    FAIL() << "a module was found";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  // opened (or not) once per process: a later search is not made
  FrameModuleSearch other;
  other.dirs = {"/another/place"};
  try {
    openFrameModule(sim, options, other);
    FAIL() << "a module was found";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
  EXPECT_FALSE(std::filesystem::exists(options.dir));
}

}  // namespace
}  // namespace fleet
