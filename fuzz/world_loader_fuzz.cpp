// Fuzzes parseWorld: the bytes are the YAML text of a world file that lives in worlds/ (so
// relative map and heightmap paths of the seed worlds resolve). Every rejection must be an
// InputError; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/world/world_loader.hpp"

namespace {
constexpr std::size_t kMaxInput = 64 * 1024;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  static const std::string path = std::string(FLEET_SOURCE_DIR) + "/worlds/fuzz.yaml";
  static const fleet::WorldLoadOptions options{fleet::readGrayPng};
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fleet::parseWorld(text, path, options);
  } catch (const fleet::InputError&) {
  }
  return 0;
}
