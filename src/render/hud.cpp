#include "fleet/render/hud.hpp"

#include "fleet/render/pixel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>

namespace fleet {
namespace {

const char* const kEllipsis = "\xE2\x80\xA6";  // U+2026

// Source-over fill of `r` (clipped to the image) with `color`.
void fillRect(Image& image, const PixelRect& r, const Rgba& color) {
  const int x0 = std::max(0, r.x);
  const int y0 = std::max(0, r.y);
  const int x1 = std::min(image.width, r.right());
  const int y1 = std::min(image.height, r.bottom());
  const float a = std::clamp(color.a, 0.0f, 1.0f);
  const float keep = 1.0f - a;
  if (a >= 1.0f) {  // opaque: one colour, no blending
    const std::uint8_t px[4] = {toByte(color.r), toByte(color.g), toByte(color.b), 255};
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) std::copy(px, px + 4, image.at(x, y));
    return;
  }
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = toByte(p[0] / 255.0f * keep + color.r * a);
      p[1] = toByte(p[1] / 255.0f * keep + color.g * a);
      p[2] = toByte(p[2] / 255.0f * keep + color.b * a);
      p[3] = 255;
    }
  }
}

// Phrases of `text` (split after ": " and ", ", so "20 moving" stays whole) packed greedily
// into lines at most `width` wide; a phrase wider than a line is elided.
std::vector<std::string> wrap(const std::string& text, int width, int size,
                              const TextPainter& painter) {
  std::vector<std::string> words;
  std::size_t start = 0;
  for (std::size_t i = 0; i + 1 < text.size(); ++i) {
    if ((text[i] == ':' || text[i] == ',') && text[i + 1] == ' ') {
      words.push_back(text.substr(start, i + 1 - start));
      start = i + 2;
    }
  }
  if (start < text.size()) words.push_back(text.substr(start));
  std::vector<std::string> lines;
  for (const std::string& w : words) {
    if (!lines.empty() && painter.measure(lines.back() + " " + w, size) <= width) {
      lines.back() += " " + w;
    } else {
      lines.push_back(w);
    }
  }
  for (std::string& l : lines) l = elide(l, width, size, painter);
  return lines;
}

HudItem makeItem(HudItem::Kind kind, std::string text, int x, int baseline, int size) {
  HudItem item;
  item.kind = kind;
  item.text = std::move(text);
  item.x = x;
  item.baseline = baseline;
  item.size = size;
  return item;
}

constexpr std::array<const char*, 6> kStateOrder = {"moving",  "replanning",  "halted",
                                                    "arrived", "unreachable", "deadlocked"};

// Columns of robot rows in a strip `inner` pixels wide.
int stripColumns(int inner, const HudMetrics& m) {
  return std::max(1, inner / (11 * m.textSize));
}

}  // namespace

HudMetrics hudMetrics(int imageHeight) {
  HudMetrics m;
  m.titleSize = std::max(13, imageHeight / 32);
  m.textSize = std::max(11, imageHeight / 44);
  m.labelSize = std::max(9, static_cast<int>(std::lround(0.7 * m.textSize)));
  m.pad = std::max(4, imageHeight / 80);
  m.lineStep = static_cast<int>(std::lround(1.3 * m.textSize));
  m.swatch = std::max(6, static_cast<int>(std::lround(0.72 * m.textSize)));
  return m;
}

FrameLayout frameLayout(int width, int height, double mapWidth, double mapHeight,
                        std::size_t robots) {
  const HudMetrics m = hudMetrics(height);
  // a side panel about a quarter of the width (room for ~11 em of names); a strip for a
  // header and the robots' rows in columns: at least three rows, at most 30% of the height
  const int side =
      std::min(width / 2, std::max(static_cast<int>(std::lround(0.24 * width)), 11 * m.textSize));
  const auto columns = static_cast<std::size_t>(stripColumns(width - 2 * m.pad, m));
  const int rowsWanted = std::max(3, static_cast<int>((robots + columns - 1) / columns));
  const int header = 2 * m.pad + textAscent(m.titleSize) + m.textSize / 4 + textDescent(m.textSize);
  const int strip =
      std::min({height / 2, header + rowsWanted * m.lineStep,
                std::max(header + 3 * m.lineStep, static_cast<int>(std::lround(0.3 * height)))});
  bool useStrip = false;
  if (mapWidth > 0.0 && mapHeight > 0.0) {
    const double sideScale = std::min((width - side) / mapWidth, height / mapHeight);
    const double stripScale = std::min(width / mapWidth, (height - strip) / mapHeight);
    useStrip = stripScale > sideScale;
  } else {
    useStrip = height > 1.15 * width;
  }
  FrameLayout layout;
  if (useStrip) {
    layout.view = {0, 0, width, height - strip};
    layout.panel = {0, height - strip, width, strip};
  } else {
    layout.view = {0, 0, width - side, height};
    layout.panel = {width - side, 0, side, height};
  }
  return layout;
}

namespace {

// `text` at most `maxWidth` wide: whole if it fits, else the most characters that fit with
// "…" between its start and its end, the end keeping `endShare` of them (rounded up)
std::string shorten(const std::string& text, int maxWidth, int size, const TextPainter& painter,
                    double endShare) {
  if (painter.measure(text, size) <= maxWidth) return text;
  std::vector<std::size_t> starts;  // of each UTF-8 character, then the end
  for (std::size_t i = 0; i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) starts.push_back(i);
  starts.push_back(text.size());
  const std::size_t characters = starts.size() - 1;
  for (std::size_t kept = characters; kept-- > 0;) {
    const auto tail = static_cast<std::size_t>(std::ceil(static_cast<double>(kept) * endShare));
    std::string head = text.substr(0, starts[kept - tail]);
    while (!head.empty() && head.back() == ' ') head.pop_back();
    const std::string shorter =
        head + std::string(kEllipsis) + text.substr(starts[characters - tail]);
    if (painter.measure(shorter, size) <= maxWidth) return shorter;
  }
  return std::string();  // not even "…" fits
}

}  // namespace

std::string elide(const std::string& text, int maxWidth, int size, const TextPainter& painter) {
  return shorten(text, maxWidth, size, painter, 0.0);
}

std::string elideName(const std::string& name, int maxWidth, int size, const TextPainter& painter) {
  return shorten(name, maxWidth, size, painter, 0.5);
}

std::string hudSummary(const std::vector<HudRobot>& robots, std::size_t from) {
  std::vector<std::pair<std::string, int>> counts;
  for (const char* s : kStateOrder) counts.emplace_back(s, 0);
  for (std::size_t i = from; i < robots.size(); ++i) {
    auto it = std::find_if(counts.begin(), counts.end(),
                           [&](const auto& c) { return c.first == robots[i].state; });
    if (it == counts.end()) {
      counts.emplace_back(robots[i].state, 1);
    } else {
      ++it->second;
    }
  }
  std::string out = "+ " + std::to_string(robots.size() - std::min(from, robots.size())) + " more";
  bool first = true;
  for (const auto& [state, n] : counts) {
    if (n == 0) continue;
    out += (first ? ": " : ", ") + std::to_string(n) + " " + state;
    first = false;
  }
  return out;
}

HudLayout layoutHud(const SceneHud& hud, int imageHeight, const TextPainter& text) {
  HudLayout layout;
  const PixelRect& p = hud.panel;
  if (p.empty()) return layout;
  const HudMetrics m = hudMetrics(imageHeight);
  const bool strip = p.width > p.height;  // a strip along the bottom: columns of robots
  const int inner = std::max(0, p.width - 2 * m.pad);
  int y = p.y + m.pad + textAscent(m.titleSize);
  if (strip) {
    // title and time share the first row: the time at the right end
    const int timeWidth = text.measure(hud.time, m.textSize);
    const std::string title =
        elide(hud.title, std::max(0, inner - timeWidth - 2 * m.pad), m.titleSize, text);
    layout.items.push_back(makeItem(HudItem::Kind::Title, title, p.x + m.pad, y, m.titleSize));
    layout.items.push_back(
        makeItem(HudItem::Kind::Time, hud.time, p.right() - m.pad - timeWidth, y, m.textSize));
  } else {
    layout.items.push_back(makeItem(HudItem::Kind::Title,
                                    elide(hud.title, inner - 1, m.titleSize, text), p.x + m.pad, y,
                                    m.titleSize));
    y += m.lineStep + m.textSize / 4;
    layout.items.push_back(makeItem(HudItem::Kind::Time, elide(hud.time, inner, m.textSize, text),
                                    p.x + m.pad, y, m.textSize));
  }
  const int firstRow = y + m.lineStep + m.textSize / 4;
  const int lastBaseline = p.bottom() - m.pad - textDescent(m.textSize);
  const int rows = firstRow > lastBaseline ? 0 : (lastBaseline - firstRow) / m.lineStep + 1;
  const int columns = strip ? stripColumns(inner, m) : 1;
  const int columnWidth = columns > 0 ? inner / columns : inner;
  const int slots = rows * columns;
  auto slotAt = [&](int k) {
    return std::make_pair(p.x + m.pad + (k / std::max(1, rows)) * columnWidth,
                          firstRow + (k % std::max(1, rows)) * m.lineStep);
  };
  const int textWidth = std::max(0, columnWidth - m.pad);
  const int n = static_cast<int>(hud.robots.size());
  // as many robots as fit with the summary of the rest in the remaining slots
  int listed = std::min(n, slots);
  std::vector<std::string> summary;
  if (listed < n) {
    for (listed = std::max(0, slots - 1); listed >= 0; --listed) {
      summary = wrap(hudSummary(hud.robots, static_cast<std::size_t>(listed)), textWidth,
                     m.textSize, text);
      if (listed + static_cast<int>(summary.size()) <= slots) break;
    }
    if (listed < 0) {  // not even the summary fits whole: as much of it as does
      listed = 0;
      summary.resize(static_cast<std::size_t>(slots));
    }
  }
  const int swatchGap = std::max(3, m.textSize / 3);
  for (int i = 0; i < listed; ++i) {
    const HudRobot& r = hud.robots[static_cast<std::size_t>(i)];
    const auto [x, baseline] = slotAt(i);
    HudItem item =
        makeItem(HudItem::Kind::Robot, "", x + m.swatch + swatchGap, baseline, m.textSize);
    item.robot = i;
    item.swatch = {x, baseline - m.swatch, m.swatch, m.swatch};
    const int room = textWidth - m.swatch - swatchGap;
    // the state stays whole while the name has room for a few characters; else both elide
    const std::string state = ": " + r.state;
    const int nameRoom = room - text.measure(state, m.textSize);
    if (nameRoom >= 3 * m.textSize) {
      item.text = elideName(r.name, nameRoom, m.textSize, text) + state;
    } else {
      item.text = elide(r.name + state, room, m.textSize, text);
    }
    layout.items.push_back(item);
  }
  for (std::size_t k = 0; k < summary.size(); ++k) {
    const auto [x, baseline] = slotAt(listed + static_cast<int>(k));
    layout.items.push_back(makeItem(HudItem::Kind::Summary, summary[k], x, baseline, m.textSize));
  }
  layout.listed = listed;
  layout.more = n - listed;
  return layout;
}

std::vector<HudLabel> placeLabels(const SceneHud& hud, int imageHeight, const TextPainter& text) {
  std::vector<HudLabel> labels;
  if (!hud.labels) return labels;
  const HudMetrics m = hudMetrics(imageHeight);
  const int size = m.labelSize;
  const int lp = std::max(1, size / 5);  // padding inside the backing
  const int gap = std::max(1, size / 4);
  for (std::size_t i = 0; i < hud.robots.size(); ++i) {
    const PixelRect& f = hud.robots[i].footprint;
    if (f.empty() || !hud.mapView.intersects(f)) continue;
    HudLabel label;
    label.robot = static_cast<int>(i);
    label.text = elideName(hud.robots[i].name, 8 * size, size, text);
    if (label.text.empty()) continue;
    const int w = text.measure(label.text, size) + 2 * lp;
    const int h = textAscent(size) + textDescent(size) + lp;
    const int cx = f.x + f.width / 2;
    const int cy = f.y + f.height / 2;
    const std::array<std::pair<int, int>, 8> spots = {{
        {f.right() + gap, cy - h / 2},        // right
        {f.x - gap - w, cy - h / 2},          // left
        {cx - w / 2, f.y - gap - h},          // above
        {cx - w / 2, f.bottom() + gap},       // below
        {f.right() + gap, f.y - gap - h},     // above right
        {f.x - gap - w, f.y - gap - h},       // above left
        {f.right() + gap, f.bottom() + gap},  // below right
        {f.x - gap - w, f.bottom() + gap},    // below left
    }};
    for (const auto& [x, y] : spots) {
      const PixelRect box{x, y, w, h};
      if (!hud.mapView.encloses(box)) continue;
      const PixelRect halo{x - 1, y - 1, w + 2, h + 2};  // glyphs may overhang by a pixel
      auto hits = [&](const PixelRect& r) { return r.intersects(halo); };
      if (std::any_of(hud.keepClear.begin(), hud.keepClear.end(), hits)) continue;
      if (std::any_of(labels.begin(), labels.end(),
                      [&](const HudLabel& l) { return l.box.intersects(box); }))
        continue;
      label.box = box;
      label.x = x + lp;
      label.baseline = y + lp / 2 + textAscent(size);
      labels.push_back(label);
      break;
    }
  }
  return labels;
}

void drawHud(Image& image, const SceneHud& hud, const TextPainter& text) {
  if (hud.panel.empty() || image.width <= 0 || image.height <= 0) return;
  const Rgba panel{0.11f, 0.12f, 0.14f, 1.0f};
  const Rgba edge{0.30f, 0.32f, 0.36f, 1.0f};
  const Rgba ink{0.96f, 0.96f, 0.97f, 1.0f};
  const Rgba dim{0.72f, 0.74f, 0.78f, 1.0f};
  const PixelRect& p = hud.panel;
  fillRect(image, p, panel);
  // a one-pixel edge toward the map
  if (p.width > p.height) {
    fillRect(image, {p.x, p.y, p.width, 1}, edge);
  } else {
    fillRect(image, {p.x, p.y, 1, p.height}, edge);
  }
  const HudLayout layout = layoutHud(hud, image.height, text);
  for (const HudItem& item : layout.items) {
    switch (item.kind) {
      case HudItem::Kind::Title:
        text.draw(image, item.text, item.x, item.baseline, item.size, ink);
        if (item.size >= 16) text.draw(image, item.text, item.x + 1, item.baseline, item.size, ink);
        break;
      case HudItem::Kind::Time:
        text.draw(image, item.text, item.x, item.baseline, item.size, ink);
        break;
      case HudItem::Kind::Robot: {
        Rgba c = hud.robots[static_cast<std::size_t>(item.robot)].color;
        c.a = 1.0f;
        fillRect(image, item.swatch, edge);
        fillRect(
            image,
            {item.swatch.x + 1, item.swatch.y + 1, item.swatch.width - 2, item.swatch.height - 2},
            c);
        text.draw(image, item.text, item.x, item.baseline, item.size, ink);
        break;
      }
      case HudItem::Kind::Summary:
        text.draw(image, item.text, item.x, item.baseline, item.size, dim);
        break;
    }
  }
  const Rgba backing{0.97f, 0.97f, 0.98f, 0.78f};
  const Rgba labelInk{0.08f, 0.09f, 0.11f, 1.0f};
  const HudMetrics m = hudMetrics(image.height);
  for (const HudLabel& label : placeLabels(hud, image.height, text)) {
    fillRect(image, label.box, backing);
    text.draw(image, label.text, label.x, label.baseline, m.labelSize, labelInk);
  }
}

}  // namespace fleet
