// Fuzzes parseMovingAiMap on in-memory `.map` text; every rejection must be an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/movingai.hpp"

namespace {
constexpr std::size_t kMaxInput = 64 * 1024;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInput) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fleet::parseMovingAiMap(text, "fuzz.map");
  } catch (const fleet::InputError&) {
  }
  return 0;
}
