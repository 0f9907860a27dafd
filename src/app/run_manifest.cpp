#include "app/run_manifest.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "fleet/core/content_hash.hpp"
#include "fleet/core/output_schema.hpp"
#include "fleet/version.hpp"

namespace fleet::app {
namespace {

using Json = nlohmann::ordered_json;
namespace fs = std::filesystem;

// frames/frame_NNNNNN.png
bool isFrame(const fs::path& relative) {
  const std::string name = relative.filename().string();
  if (relative.parent_path().filename() != "frames" || name.size() != 16) return false;
  if (name.rfind("frame_", 0) != 0 || name.substr(12) != ".png") return false;
  return std::all_of(name.begin() + 6, name.begin() + 12,
                     [](char c) { return c >= '0' && c <= '9'; });
}

Json phasesJson(const PhaseSeconds& p) {
  return {{"load", p.load},         {"plan", p.plan},     {"coordinate", p.coordinate},
          {"simulate", p.simulate}, {"render", p.render}, {"write", p.write}};
}

// names and paths may hold any bytes: invalid UTF-8 becomes U+FFFD instead of throwing
std::string dump(const Json& j) {
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace

PhaseSeconds& PhaseSeconds::operator+=(const PhaseSeconds& o) {
  load += o.load;
  plan += o.plan;
  coordinate += o.coordinate;
  simulate += o.simulate;
  render += o.render;
  write += o.write;
  return *this;
}

std::vector<HashedInput> hashInputs(const std::vector<std::string>& files) {
  std::vector<HashedInput> out;
  for (const std::string& f : files) {
    if (f.empty()) continue;
    if (std::any_of(out.begin(), out.end(), [&](const HashedInput& h) { return h.path == f; }))
      continue;
    out.push_back({f, sha256OfFile(f)});
  }
  return out;
}

std::string manifestJson(const std::string& dir, const std::vector<std::string>& command,
                         const std::vector<ManifestWorld>& worlds,
                         const std::vector<std::string>& varying) {
  std::vector<std::string> files;
  std::vector<std::string> varyingFound;
  std::map<std::string, int> frames;  // frames directory -> count
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const fs::path relative = fs::relative(e.path(), dir);
    const std::string name = relative.generic_string();
    if (name == "manifest.json") continue;
    if (isFrame(relative)) {
      ++frames[relative.parent_path().generic_string()];
    } else if (std::find(varying.begin(), varying.end(), name) != varying.end()) {
      varyingFound.push_back(name);
    } else {
      files.push_back(name);
    }
  }
  // a frames directory with no frame in it (a window the run never reached) is listed too
  for (const ManifestWorld& w : worlds) {
    const fs::path framesDir = fs::path(w.dir) / "frames";
    const std::string key = framesDir.lexically_normal().generic_string();
    if (fs::is_directory(fs::path(dir) / framesDir) && !frames.count(key)) frames[key] = 0;
  }
  std::sort(files.begin(), files.end());
  std::sort(varyingFound.begin(), varyingFound.end());
  Json worldsJson = Json::array();
  for (const ManifestWorld& w : worlds) {
    Json inputs = Json::array();
    for (const HashedInput& h : w.inputs)
      inputs.push_back({{"path", h.path}, {"sha256", h.sha256}});
    worldsJson.push_back({{"name", w.name}, {"file", w.file}, {"dir", w.dir}, {"inputs", inputs}});
  }
  Json framesJson = Json::array();
  for (const auto& [framesDir, count] : frames)
    framesJson.push_back({{"dir", framesDir}, {"pattern", "frame_%06d.png"}, {"count", count}});
  const Json out = {{"schema_version", kOutputSchemaVersion},
                    {"fleet_version", FLEET_VERSION},
                    {"command", command},
                    {"worlds", worldsJson},
                    {"files", files},
                    {"frames", framesJson},
                    {"varying_files", varyingFound}};
  return dump(out);
}

std::string timingsJson(double total, const PhaseSeconds& all,
                        const std::vector<std::string>& worldNames,
                        const std::vector<PhaseSeconds>& perWorld) {
  Json worlds = Json::array();
  for (std::size_t i = 0; i < worldNames.size() && i < perWorld.size(); ++i) {
    Json w = {{"name", worldNames[i]}};
    w.update(phasesJson(perWorld[i]));
    worlds.push_back(w);
  }
  Json out = {{"schema_version", kOutputSchemaVersion},
              {"note", "wall-clock seconds of this run; they differ from run to run"},
              {"total", total}};
  out.update(phasesJson(all));
  out["worlds"] = worlds;
  return dump(out);
}

}  // namespace fleet::app
