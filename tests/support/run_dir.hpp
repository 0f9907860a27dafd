#pragma once

// Scratch directories and listings for tests of `fleet run` output directories: what is there,
// and what its manifest.json says is there.

#include <gtest/gtest.h>

#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace fleet::testing {

/// Writes `text` to `path` (bytes as given).
inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

/// A fresh, empty scratch directory `fleet_outdir_<name>` for one test.
inline std::string runScratch(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "fleet_outdir_" + name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Every regular file under `dir`, relative, sorted.
inline std::set<std::string> filesUnder(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out.insert(std::filesystem::relative(e.path(), dir).generic_string());
  return out;
}

/// The number of regular files in `dir` (0 when it is not a directory).
inline std::size_t framesIn(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) return 0;
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) n += e.is_regular_file() ? 1 : 0;
  return n;
}

/// The files a manifest accounts for: listed, varying, frames expanded, plus itself.
inline std::set<std::string> manifestFiles(const nlohmann::json& m) {
  std::set<std::string> out = {"manifest.json"};
  for (const auto& f : m["files"]) out.insert(f.get<std::string>());
  for (const auto& f : m["varying_files"]) out.insert(f.get<std::string>());
  for (const auto& frames : m["frames"]) {
    char name[32];
    for (int i = 0; i < frames["count"].get<int>(); ++i) {
      std::snprintf(name, sizeof name, "frame_%06d.png", i);
      out.insert(frames["dir"].get<std::string>() + "/" + name);
    }
  }
  return out;
}

}  // namespace fleet::testing
