#include "fleet/world/world_overrides.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/movingai_scenario.hpp"
#include "fleet/world/world_loader.hpp"
#include "world/yaml_reader.hpp"

namespace fleet {
namespace {

[[noreturn]] void paramError(const WorldOverride& o, const std::string& message) {
  throw InputError(Diagnostic{{"fleet", 0, 0}, "--param " + o.name, message});
}

std::vector<std::string> splitDots(const std::string& name) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = name.find('.', begin);
    parts.push_back(name.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin));
    if (dot == std::string::npos) return parts;
    begin = dot + 1;
  }
}

// the robot named `name` in the `robots` list, as its index
std::size_t robotIndex(const YAML::Node& robots, const std::string& name, const WorldOverride& o,
                       const std::string& file) {
  std::string names;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const YAML::Node r = robots[i];
    if (!r.IsMap() || !r["name"] || !r["name"].IsScalar()) continue;
    if (r["name"].Scalar() == name) return i;
    names += (names.empty() ? "" : ", ") + r["name"].Scalar();
  }
  paramError(o, "no robot named \"" + name + "\" in " + file + " (robots: " + names + ")");
}

// The loader's field path of an override (`robots.Jay.speed` -> `robots[0].speed`).
std::string loaderPath(const YAML::Node& root, const WorldOverride& o, const std::string& file) {
  const std::vector<std::string> parts = splitDots(o.name);
  if (parts.size() >= 3 && parts[0] == "robots" && root["robots"] && root["robots"].IsSequence()) {
    std::string path =
        "robots[" + std::to_string(robotIndex(root["robots"], parts[1], o, file)) + "]";
    for (std::size_t i = 2; i < parts.size(); ++i) path += "." + parts[i];
    return path;
  }
  return o.name;
}

void applyOne(YAML::Node& root, const WorldOverride& o, const std::string& file) {
  const std::vector<std::string> parts = splitDots(o.name);
  for (const std::string& p : parts)
    if (p.empty()) paramError(o, "expected a dotted key such as weights.turn");
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    paramError(o, "value \"" + o.value + "\" is not valid YAML: " + e.msg);
  }
  if (!value.IsScalar()) paramError(o, "value \"" + o.value + "\" must be a single scalar");
  // walk with references to nodes (yaml-cpp nodes are handles: assignment through them edits
  // the document)
  std::vector<YAML::Node> chain{root};
  std::string where;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node& at = chain.back();
    where += (where.empty() ? "" : ".") + parts[i];
    YAML::Node next;
    if (at.IsSequence()) {
      if (i != 1 || parts[0] != "robots")
        paramError(o, "\"" + where + "\" is inside a list; only robots.NAME.key picks list items");
      next = at[robotIndex(at, parts[i], o, file)];
    } else if (at.IsMap() || at.IsNull() || !at.IsDefined()) {
      if (parts[i] == "robots" && (!at[parts[i]] || !at[parts[i]].IsSequence()))
        paramError(o, "the world has no robots list");
      next = at[parts[i]];
      if (next.IsDefined() && next.IsScalar())
        paramError(o, "\"" + where + "\" is a value, not a map of keys");
    } else {
      paramError(o, "cannot set a key below \"" + where + "\"");
    }
    chain.push_back(next);
  }
  YAML::Node parent = chain.back();
  if (parent.IsSequence()) paramError(o, "\"" + o.name + "\" names a list; give a key below it");
  parent[parts.back()] = value;
}

// a relative path at node[key] (resolved against the world file) made relative to `dir`
void rebase(YAML::Node node, const char* key, const std::string& file, const std::string& dir) {
  if (!node || !node.IsMap() || !node[key] || !node[key].IsScalar()) return;
  namespace fs = std::filesystem;
  const fs::path path = node[key].Scalar();
  if (path.is_absolute()) return;
  std::error_code ec;
  const fs::path target = fs::absolute(fs::path(file).parent_path() / path, ec);
  const fs::path from = fs::absolute(dir, ec);
  fs::path rel = target.lexically_normal().lexically_relative(from.lexically_normal());
  node[key] = (rel.empty() ? target : rel).string();
}

std::string describeOverrides(const std::vector<WorldOverride>& overrides) {
  std::string s;
  for (const WorldOverride& o : overrides) s += (s.empty() ? "" : ", ") + o.name + "=" + o.value;
  return s;
}

bool concerns(const std::string& field, const std::string& path) {
  auto startsWith = [](const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0 &&
           (s.size() == prefix.size() || s[prefix.size()] == '.' || s[prefix.size()] == '[');
  };
  return !field.empty() && (startsWith(field, path) || startsWith(path, field));
}

}  // namespace

std::string applyWorldOverrides(const std::string& yamlText, const std::string& fileName,
                                const std::vector<WorldOverride>& overrides,
                                const std::string& rebaseTo) {
  YAML::Node root = loadSingleDocument(yamlText, fileName);
  if (!root.IsMap()) failAt(fileName, root.Mark(), "expected a map of world settings");
  for (const WorldOverride& o : overrides) applyOne(root, o, fileName);
  if (!rebaseTo.empty()) {
    rebase(root["map"], "movingai", fileName, rebaseTo);
    if (root["terrain"]) rebase(root["terrain"]["heightmap"], "png", fileName, rebaseTo);
  }
  YAML::Emitter out;
  out << root;
  return std::string(out.c_str()) + "\n";
}

WorldSpec parseWorldWithOverrides(const std::string& yamlText, const std::string& fileName,
                                  const std::vector<WorldOverride>& overrides,
                                  const WorldLoadOptions& options) {
  WorldSpec base = parseWorld(yamlText, fileName, options);  // the file's own errors first
  if (overrides.empty()) return base;
  const std::string text = applyWorldOverrides(yamlText, fileName, overrides);
  try {
    WorldSpec spec = parseWorld(text, fileName, options);
    spec.sourcePath = base.sourcePath;
    return spec;
  } catch (const InputError& e) {
    const YAML::Node root = loadSingleDocument(yamlText, fileName);
    const Diagnostic& d = e.diagnostic();
    std::vector<WorldOverride> culprits;
    for (const WorldOverride& o : overrides)
      if (concerns(d.field, loaderPath(root, o, fileName))) culprits.push_back(o);
    if (culprits.empty()) culprits = overrides;
    std::string field = "--param " + describeOverrides(culprits);
    std::string message = fileName + ": " + (d.field.empty() ? "" : d.field + ": ") + d.message;
    throw InputError(Diagnostic{{"fleet", 0, 0}, field, message});
  }
}

WorldSpec loadMovingAiScenarioWorldWithOverrides(const std::string& mapPath,
                                                 const std::string& scenPath, int agents,
                                                 int offset,
                                                 const std::vector<WorldOverride>& overrides,
                                                 const WorldLoadOptions& options) {
  namespace fs = std::filesystem;
  for (const WorldOverride& o : overrides) {
    const std::string top = o.name.substr(0, o.name.find('.'));
    if (top == "map" || top == "scenario")
      paramError(o, "the instance's " + top +
                        " is given by --map, --scen, --agents and --offset, not by --param");
  }
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << scenarioWorldName(scenPath, agents, offset);
  out << YAML::Key << "map" << YAML::Value << YAML::BeginMap << YAML::Key << "movingai"
      << YAML::Value << fs::absolute(mapPath).string() << YAML::EndMap;
  out << YAML::Key << "scenario" << YAML::Value << YAML::BeginMap << YAML::Key << "movingai"
      << YAML::Value << fs::absolute(scenPath).string() << YAML::Key << "agents" << YAML::Value
      << agents << YAML::Key << "offset" << YAML::Value << offset << YAML::EndMap;
  out << YAML::EndMap;
  WorldSpec spec =
      parseWorldWithOverrides(std::string(out.c_str()) + "\n", scenPath, overrides, options);
  // as loadMovingAiScenarioWorld records them (the manifest hashes these files)
  spec.sourcePath = scenPath;
  spec.mapPath = mapPath;
  spec.scenarioPath.clear();
  return spec;
}

}  // namespace fleet
