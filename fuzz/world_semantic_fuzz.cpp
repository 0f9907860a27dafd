// Semantic fuzzing of whole runs: the bytes choose one of the shipped worlds (worlds/*.yaml)
// and a list of mutations of its YAML tree — numbers replaced by boundary or scaled values,
// keys removed, list entries duplicated or dropped, scalars turned into other types — then the
// mutated world is loaded and, when it loads, simulated for a bounded number of steps.
// A load may only fail with an InputError; a run may not fail at all (an exception, a crash,
// a sanitizer report or a hang of one input past -timeout are findings).
#include <fuzzer/FuzzedDataProvider.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "fleet/core/diagnostic.hpp"
#include "fleet/render/image.hpp"
#include "fleet/sim/simulation.hpp"
#include "fleet/world/world_loader.hpp"

namespace {

constexpr int kMaxMutations = 8;
constexpr std::uint64_t kMaxSteps = 400;  // simulated steps per input (bounded run)
constexpr std::size_t kMaxRobots = 60;    // bigger teams are legal but too slow per input

struct SeedWorld {
  std::string path;
  std::string text;
};

// worlds/*.yaml, sorted by name so the byte -> world mapping is stable
const std::vector<SeedWorld>& seedWorlds() {
  static const std::vector<SeedWorld> worlds = [] {
    std::vector<SeedWorld> out;
    const std::filesystem::path dir = std::filesystem::path(FLEET_SOURCE_DIR) / "worlds";
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".yaml") {
        std::ifstream in(entry.path(), std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        out.push_back({entry.path().string(), text.str()});
      }
    std::sort(out.begin(), out.end(),
              [](const SeedWorld& a, const SeedWorld& b) { return a.path < b.path; });
    return out;
  }();
  return worlds;
}

// every node of the tree in document order (maps: values; sequences: elements)
void collect(YAML::Node node, std::vector<YAML::Node>& out) {
  out.push_back(node);
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) collect(it->second, out);
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) collect(node[i], out);
  }
}

// numbers that sit on or beyond the limits a world's fields have
double boundaryNumber(FuzzedDataProvider& in) {
  static const double kValues[] = {0.0,
                                   -0.0,
                                   1.0,
                                   -1.0,
                                   0.5,
                                   2.0,
                                   1e-9,
                                   1e-4,
                                   3e-4,
                                   0.05,
                                   0.25,
                                   0.999,
                                   1.001,
                                   3.0,
                                   10.0,
                                   64.0,
                                   200.0,
                                   1000.0,
                                   1e6,
                                   1e9,
                                   1e300,
                                   -1e9,
                                   16.0,
                                   8192,
                                   16384,
                                   255.0,
                                   256.0,
                                   65535.0,
                                   1e-300,
                                   std::numeric_limits<double>::infinity(),
                                   std::numeric_limits<double>::quiet_NaN()};
  return in.PickValueInArray(kValues);
}

std::string numberText(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

void mutate(YAML::Node root, FuzzedDataProvider& in) {
  std::vector<YAML::Node> nodes;
  collect(root, nodes);
  if (nodes.empty()) return;
  YAML::Node node = nodes[in.ConsumeIntegralInRange<std::size_t>(0, nodes.size() - 1)];
  switch (in.ConsumeIntegralInRange(0, 7)) {
    case 0:  // a boundary number
      if (node.IsScalar()) node = numberText(boundaryNumber(in));
      break;
    case 1: {  // the number scaled
      if (!node.IsScalar()) break;
      double v = 0.0;
      if (!YAML::convert<double>::decode(node, v)) break;
      const double factors[] = {0.0, -1.0, 0.5, 2.0, 10.0, 1e-3, 1e3, 1e-6, 1e6};
      node = numberText(v * in.PickValueInArray(factors));
      break;
    }
    case 2:  // an arbitrary small integer
      if (node.IsScalar()) node = std::to_string(in.ConsumeIntegralInRange(-3, 300));
      break;
    case 3: {  // a key removed
      if (!node.IsMap() || node.size() == 0) break;
      std::vector<std::string> keys;
      for (auto it = node.begin(); it != node.end(); ++it) keys.push_back(it->first.Scalar());
      node.remove(keys[in.ConsumeIntegralInRange<std::size_t>(0, keys.size() - 1)]);
      break;
    }
    case 4:  // a list entry duplicated (a copy: robots with the same name, obstacles twice)
      if (node.IsSequence() && node.size() > 0 && node.size() < 64)
        node.push_back(
            YAML::Clone(node[in.ConsumeIntegralInRange<std::size_t>(0, node.size() - 1)]));
      break;
    case 5:  // a list entry dropped
      if (node.IsSequence() && node.size() > 0)
        node.remove(in.ConsumeIntegralInRange<std::size_t>(0, node.size() - 1));
      break;
    case 6: {  // a scalar turned into text (names, colours, enum values)
      if (!node.IsScalar()) break;
      node = in.ConsumeRandomLengthString(24);
      break;
    }
    default:  // a value turned into a list or a map
      if (in.ConsumeBool()) {
        YAML::Node list(YAML::NodeType::Sequence);
        list.push_back(numberText(boundaryNumber(in)));
        list.push_back(numberText(boundaryNumber(in)));
        node = list;
      } else {
        node = YAML::Node(YAML::NodeType::Map);
      }
      break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  const std::vector<SeedWorld>& seeds = seedWorlds();
  if (seeds.empty()) return 0;
  const SeedWorld& seed = seeds[in.ConsumeIntegralInRange<std::size_t>(0, seeds.size() - 1)];
  YAML::Node root = YAML::Load(seed.text);
  const int mutations = in.ConsumeIntegralInRange(1, kMaxMutations);
  for (int i = 0; i < mutations && in.remaining_bytes() > 0; ++i) mutate(root, in);
  YAML::Emitter emitter;
  emitter << root;
  static const fleet::WorldLoadOptions options{fleet::readGrayPng};
  fleet::WorldSpec world;
  try {
    world = fleet::parseWorld(emitter.c_str(), seed.path, options);
  } catch (const fleet::InputError&) {
    return 0;
  }
  if (world.robots.size() > kMaxRobots) return 0;
  fleet::Simulation sim(world, 1);
  for (std::uint64_t i = 0; i < kMaxSteps && !sim.finished(); ++i) sim.step();
  (void)sim.summary();
  return 0;
}
