#include "fleet/world/movingai.hpp"

#include <charconv>
#include <fstream>
#include <sstream>

#include "fleet/core/diagnostic.hpp"
#include "fleet/world/input_file.hpp"

namespace fleet {
namespace {

constexpr int kMaxMapSide = 8192;

[[noreturn]] void fail(const std::string& path, int line, int column, const std::string& field,
                       const std::string& message) {
  throw InputError(Diagnostic{{path, line, column}, field, message});
}

std::string readFile(const std::string& path) {
  return readInputFile(path);
}

// splits text into lines, dropping a trailing '\r' from each
std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    begin = end + 1;
  }
  return lines;
}

// the words of a header line, each with its 1-based column (words are split at spaces and tabs)
std::vector<std::pair<std::string, int>> wordsOf(const std::string& line) {
  std::vector<std::pair<std::string, int>> words;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line[i] == ' ' || line[i] == '\t') {
      ++i;
      continue;
    }
    const std::size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    words.emplace_back(line.substr(begin, i - begin), static_cast<int>(begin) + 1);
  }
  return words;
}

// fails unless the header line has exactly `count` words (the first is already checked)
void checkWordCount(const std::vector<std::pair<std::string, int>>& words, std::size_t count,
                    const std::string& path, int lineNo, const std::string& field,
                    const std::string& form) {
  if (words.size() > count)
    fail(path, lineNo, words[count].second, field,
         "unexpected `" + words[count].first + "` after `" + form + "`");
  if (words.size() < count)
    fail(path, lineNo,
         words.empty() ? 1 : words.back().second + static_cast<int>(words.back().first.size()),
         field, "expected `" + form + "`");
}

// parses "<key> <int>" header lines of a .map file
int parseHeaderInt(const std::string& line, const std::string& key, const std::string& path,
                   int lineNo) {
  const auto words = wordsOf(line);
  if (words.empty() || words[0].first != key)
    fail(path, lineNo, 1, key, "expected `" + key + " N`, found `" + line + "`");
  checkWordCount(words, 2, path, lineNo, key, key + " N");
  const std::string& number = words[1].first;
  int value = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (ec != std::errc{} || end != number.data() + number.size() || value <= 0 ||
      value > kMaxMapSide)
    fail(path, lineNo, words[1].second, key,
         "expected an integer in 1.." + std::to_string(kMaxMapSide) + ", found `" + number + "`");
  return value;
}

// fails unless the first line is `type octile` (the only grid type Fleet reads)
void checkTypeLine(const std::vector<std::string>& lines, const std::string& path) {
  const auto words = lines.empty() ? std::vector<std::pair<std::string, int>>{} : wordsOf(lines[0]);
  if (words.empty() || words[0].first != "type")
    fail(path, 1, 1, "type", "expected `type octile` on the first line");
  checkWordCount(words, 2, path, 1, "type", "type octile");
  if (words[1].first != "octile")
    fail(path, 1, words[1].second, "type",
         "unsupported map type `" + words[1].first + "`; only `type octile` maps are read");
}

template <class T>
bool parseNumber(const std::string& s, T& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && end == s.data() + s.size();
}

}  // namespace

MovingAiMap parseMovingAiMap(const std::string& text, const std::string& path) {
  const std::vector<std::string> lines = splitLines(text);
  checkTypeLine(lines, path);
  int height = 0;
  int width = 0;
  std::size_t row0 = 0;
  // header: type, height, width (either order), then `map`
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int lineNo = static_cast<int>(i) + 1;
    const std::string& line = lines[i];
    const std::string first = wordsOf(line).empty() ? "" : wordsOf(line)[0].first;
    if ((first == "height" && height != 0) || (first == "width" && width != 0))
      fail(path, lineNo, 1, first, "a second `" + first + "` line");
    if (first == "height") {
      height = parseHeaderInt(line, "height", path, lineNo);
    } else if (first == "width") {
      width = parseHeaderInt(line, "width", path, lineNo);
    } else if (line == "map") {
      row0 = i + 1;
      break;
    } else {
      fail(path, lineNo, 1, "header",
           "expected `height N`, `width N` or `map`, found `" + line + "`");
    }
  }
  if (row0 == 0) fail(path, static_cast<int>(lines.size()), 1, "map", "missing `map` line");
  if (height == 0) fail(path, static_cast<int>(row0), 1, "height", "missing `height N` line");
  if (width == 0) fail(path, static_cast<int>(row0), 1, "width", "missing `width N` line");
  if (lines.size() - row0 < static_cast<std::size_t>(height))
    fail(path, static_cast<int>(lines.size()) + 1, 1, "map",
         "expected " + std::to_string(height) + " rows, found " +
             std::to_string(lines.size() - row0));

  MovingAiMap map{path, Grid<std::uint8_t>(width, height, 0)};
  for (int r = 0; r < height; ++r) {
    const std::string& line = lines[row0 + r];
    const int lineNo = static_cast<int>(row0) + r + 1;
    if (static_cast<int>(line.size()) != width)
      fail(path, lineNo, std::min(static_cast<int>(line.size()), width) + 1, "map",
           "row " + std::to_string(r) + " has " + std::to_string(line.size()) +
               " characters, expected " + std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = line[x];
      if (c < 0x20 || c > 0x7e)
        fail(path, lineNo, x + 1, "map", "unexpected non-printable character in the map");
      map.blocked.at(x, height - 1 - r) = (c == '.' || c == 'G') ? 0 : 1;
    }
  }
  for (std::size_t i = row0 + height; i < lines.size(); ++i)
    if (!lines[i].empty())
      fail(path, static_cast<int>(i) + 1, 1, "map",
           "unexpected text after the " + std::to_string(height) + " map rows");
  return map;
}

MovingAiMap loadMovingAiMap(const std::string& path) {
  return parseMovingAiMap(readFile(path), path);
}

std::vector<MovingAiQuery> parseMovingAiScenarios(const std::string& text,
                                                  const std::string& path) {
  const std::vector<std::string> lines = splitLines(text);
  const auto version =
      lines.empty() ? std::vector<std::pair<std::string, int>>{} : wordsOf(lines[0]);
  if (version.empty() || version[0].first != "version")
    fail(path, 1, 1, "version", "expected `version 1` on the first line");
  checkWordCount(version, 2, path, 1, "version", "version 1");
  if (version[1].first != "1" && version[1].first != "1.0")
    fail(path, 1, version[1].second, "version",
         "unsupported scenario version `" + version[1].first + "`; expected `version 1`");
  std::vector<MovingAiQuery> queries;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const int lineNo = static_cast<int>(i) + 1;
    if (lines[i].empty()) continue;
    std::vector<std::string> fields;
    std::vector<int> columns;
    std::size_t begin = 0;
    while (true) {
      const std::size_t tab = lines[i].find('\t', begin);
      fields.push_back(lines[i].substr(begin, tab == std::string::npos ? tab : tab - begin));
      columns.push_back(static_cast<int>(begin) + 1);
      if (tab == std::string::npos) break;
      begin = tab + 1;
    }
    if (fields.size() != 9)
      fail(path, lineNo, fields.size() > 9 ? columns[9] : static_cast<int>(lines[i].size()) + 1,
           "row", "expected 9 tab-separated fields, found " + std::to_string(fields.size()));
    static const char* kNames[9] = {"bucket",  "map",    "width",  "height",        "start_x",
                                    "start_y", "goal_x", "goal_y", "optimal_length"};
    MovingAiQuery q;
    q.map = fields[1];
    int* ints[7] = {&q.bucket, nullptr, &q.mapWidth, &q.mapHeight, &q.startX, &q.startY, &q.goalX};
    for (int f = 0; f < 8; ++f) {
      if (f == 1) continue;
      int* target = f == 7 ? &q.goalY : ints[f];
      if (!parseNumber(fields[f], *target) || *target < 0)
        fail(path, lineNo, columns[f], kNames[f],
             "expected a non-negative integer, found `" + fields[f] + "`");
    }
    if (!parseNumber(fields[8], q.optimalLength) || !(q.optimalLength >= 0) ||
        q.optimalLength > 1e12)
      fail(path, lineNo, columns[8], kNames[8],
           "expected a non-negative number, found `" + fields[8] + "`");
    queries.push_back(q);
  }
  return queries;
}

std::vector<MovingAiQuery> loadMovingAiScenarios(const std::string& path) {
  return parseMovingAiScenarios(readFile(path), path);
}

}  // namespace fleet
