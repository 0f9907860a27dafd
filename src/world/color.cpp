#include "fleet/world/color.hpp"

#include <array>
#include <cmath>
#include <string>

#include "world/yaml_reader.hpp"

namespace fleet {
namespace {

struct NamedColor {
  std::string_view name;
  Rgb rgb;
};

// a coherent, saturated palette that reads well on a light floor; gray matches ObstacleSpec
constexpr std::array<NamedColor, 14> kNamedColors{{
    {"red", {220, 38, 38}},
    {"green", {22, 163, 74}},
    {"blue", {37, 99, 235}},
    {"yellow", {234, 179, 8}},
    {"orange", {249, 115, 22}},
    {"purple", {147, 51, 234}},
    {"pink", {236, 72, 153}},
    {"cyan", {6, 182, 212}},
    {"magenta", {217, 70, 239}},
    {"brown", {146, 64, 14}},
    {"gray", {128, 128, 128}},
    {"grey", {128, 128, 128}},
    {"black", {0, 0, 0}},
    {"white", {255, 255, 255}},
}};

// robot colours in the order robots get them: the report's red and green first
constexpr std::array<std::string_view, 10> kRobotPalette{
    "red", "green", "blue", "orange", "purple", "cyan", "pink", "yellow", "brown", "magenta"};

char lower(char c) {
  return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
}

int hexDigit(char c) {
  c = lower(c);
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::uint8_t channel(double v) {
  return static_cast<std::uint8_t>(std::lround(v * 255.0));
}

}  // namespace

std::optional<Rgb> parseColor(std::string_view text) {
  if (text.size() == 7 && text[0] == '#') {
    int v[6];
    for (std::size_t i = 0; i < 6; ++i)
      if ((v[i] = hexDigit(text[i + 1])) < 0) return std::nullopt;
    return Rgb{static_cast<std::uint8_t>(v[0] * 16 + v[1]),
               static_cast<std::uint8_t>(v[2] * 16 + v[3]),
               static_cast<std::uint8_t>(v[4] * 16 + v[5])};
  }
  std::string name(text);
  for (char& c : name) c = lower(c);
  for (const NamedColor& c : kNamedColors)
    if (c.name == name) return c.rgb;
  return std::nullopt;
}

Rgb defaultRobotColor(std::size_t i) {
  if (i < kRobotPalette.size()) return *parseColor(kRobotPalette[i]);
  // beyond the palette: hues spaced by the golden angle, fixed saturation and value
  const double hue = std::fmod(static_cast<double>(i) * 137.50776405, 360.0) / 60.0;
  const double s = 0.65;
  const double v = 0.85;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s);
  const double q = v * (1 - s * f);
  const double t = v * (1 - s * (1 - f));
  switch (static_cast<int>(hue)) {
    case 0:
      return {channel(v), channel(t), channel(p)};
    case 1:
      return {channel(q), channel(v), channel(p)};
    case 2:
      return {channel(p), channel(v), channel(t)};
    case 3:
      return {channel(p), channel(q), channel(v)};
    case 4:
      return {channel(t), channel(p), channel(v)};
    default:
      return {channel(v), channel(p), channel(q)};
  }
}

std::vector<std::string> colorNames() {
  std::vector<std::string> names;
  for (const NamedColor& c : kNamedColors) names.emplace_back(c.name);
  return names;
}

}  // namespace fleet
