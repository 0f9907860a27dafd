// The HUD's layout without GL: where the panel goes, what it lists, elision, labels, glyphs.

#include "fleet/render/hud.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

namespace fleet {
namespace {

const std::string kEllipsis = "\xE2\x80\xA6";

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::vector<HudRobot> robots(int n, int halted = 0) {
  std::vector<HudRobot> out;
  for (int i = 0; i < n; ++i) {
    HudRobot r;
    r.name = "r" + std::to_string(i);
    r.color = {0.1f * (i % 10), 0.5f, 0.2f, 1};
    r.state = i >= n - halted ? "halted" : "moving";
    out.push_back(r);
  }
  return out;
}

SceneHud sideHud(int width, int height, std::vector<HudRobot> list) {
  const FrameLayout layout = frameLayout(width, height);
  SceneHud hud;
  hud.title = "dense";
  hud.time = "t = 3.0 s";
  hud.robots = std::move(list);
  hud.panel = layout.panel;
  hud.mapView = layout.view;
  return hud;
}

int count(const HudLayout& layout, HudItem::Kind kind) {
  int n = 0;
  for (const HudItem& item : layout.items) n += item.kind == kind ? 1 : 0;
  return n;
}

TEST(HudLayout, FrameLayoutSplitsTheImageWithoutOverlap) {
  for (const auto& [w, h, mw, mh] : std::vector<std::array<double, 4>>{
           {800, 800, 0, 0}, {800, 480, 22.5, 12.5}, {600, 600, 41.5, 41.5}, {400, 800, 0, 0}}) {
    const FrameLayout l = frameLayout(int(w), int(h), mw, mh);
    EXPECT_FALSE(l.view.empty());
    EXPECT_FALSE(l.panel.empty());
    EXPECT_FALSE(l.view.intersects(l.panel)) << w << "x" << h;
    EXPECT_EQ(l.view.width * l.view.height + l.panel.width * l.panel.height, int(w * h));
    const PixelRect image{0, 0, int(w), int(h)};
    EXPECT_TRUE(image.encloses(l.view));
    EXPECT_TRUE(image.encloses(l.panel));
  }
  // a wide map in a wide image gets a strip below it, a tall image too
  EXPECT_GT(frameLayout(800, 480, 22.5, 12.5).panel.width, 700);
  EXPECT_GT(frameLayout(400, 800).panel.width, 300);
  // a square perspective frame gets a side panel on the right
  const FrameLayout square = frameLayout(800, 800);
  EXPECT_EQ(square.panel.height, 800);
  EXPECT_EQ(square.panel.right(), 800);
}

TEST(HudLayout, TopViewFitsANonSquareMapsAspect) {
  // narrow_crossing: 21 x 11 cells at 800 x 480 used a 448 x 234 px floor before
  const FrameLayout l = frameLayout(800, 480, 21 + 1.5, 11 + 1.5);
  const SceneCamera camera =
      defaultCamera(21, 11, SceneCamera::Kind::Top, 0, 0, double(l.view.width) / l.view.height);
  const Eigen::Vector3d lo = projectToPixel(camera, l.view, {-0.5, -0.5, 0});
  const Eigen::Vector3d hi = projectToPixel(camera, l.view, {20.5, 10.5, 0});
  const double floorWidth = hi.x() - lo.x();
  const double floorHeight = lo.y() - hi.y();
  EXPECT_GT(floorWidth, 1.3 * 448);
  EXPECT_GT(floorHeight, 1.3 * 234);
  EXPECT_NEAR(floorWidth / floorHeight, 21.0 / 11.0, 1e-9);  // square cells
  // the floor is inside the view, and fills it along one side up to the 0.75-cell margin
  EXPECT_GE(lo.x(), l.view.x);
  EXPECT_LE(hi.x(), l.view.right());
  EXPECT_GE(hi.y(), l.view.y);
  EXPECT_LE(lo.y(), l.view.bottom());
  const double cell = floorWidth / 21.0;
  EXPECT_TRUE(std::abs(floorWidth + 1.5 * cell - l.view.width) < 1.0 ||
              std::abs(floorHeight + 1.5 * cell - l.view.height) < 1.0);
}

TEST(HudLayout, ListsEveryRobotWithASwatchWhenTheyFit) {
  const TextPainter text;
  const SceneHud hud = sideHud(600, 600, robots(3));
  const HudLayout layout = layoutHud(hud, 600, text);
  EXPECT_EQ(layout.listed, 3);
  EXPECT_EQ(layout.more, 0);
  EXPECT_EQ(count(layout, HudItem::Kind::Robot), 3);
  EXPECT_EQ(count(layout, HudItem::Kind::Summary), 0);
  EXPECT_EQ(count(layout, HudItem::Kind::Title), 1);
  EXPECT_EQ(count(layout, HudItem::Kind::Time), 1);
  int previous = -1;
  for (const HudItem& item : layout.items) {
    if (item.kind != HudItem::Kind::Robot) continue;
    EXPECT_EQ(item.robot, previous + 1);  // id order
    previous = item.robot;
    EXPECT_FALSE(item.swatch.empty());
    EXPECT_TRUE(hud.panel.encloses(item.swatch));
    EXPECT_LT(item.swatch.right(), item.x);  // the swatch left of the text
    EXPECT_EQ(item.text, hud.robots[std::size_t(item.robot)].name + ": moving");
  }
}

TEST(HudLayout, SummarisesTheRobotsThatDoNotFit) {
  const TextPainter text;
  for (const int n : {50, 1000}) {
    const SceneHud hud = sideHud(600, 600, robots(n, 7));
    const HudLayout layout = layoutHud(hud, 600, text);
    EXPECT_GT(layout.listed, 10);
    EXPECT_LT(layout.listed, 40);
    EXPECT_EQ(layout.listed + layout.more, n);
    EXPECT_EQ(count(layout, HudItem::Kind::Robot), layout.listed);
    ASSERT_GE(count(layout, HudItem::Kind::Summary), 1);
    std::string summary;
    for (const HudItem& item : layout.items) {
      if (item.kind != HudItem::Kind::Summary) continue;
      // wrapped between phrases: every continued line starts with a count
      if (!summary.empty()) {
        EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(item.text[0]))) << item.text;
      }
      summary += (summary.empty() ? "" : " ") + item.text;
    }
    EXPECT_EQ(summary, "+ " + std::to_string(layout.more) +
                           " more: " + std::to_string(layout.more - 7) + " moving, 7 halted");
    // everything inside the panel: text within its width, rows above its bottom
    for (const HudItem& item : layout.items) {
      EXPECT_GE(item.x, hud.panel.x);
      EXPECT_LE(item.x + text.measure(item.text, item.size), hud.panel.right()) << item.text;
      EXPECT_LT(item.baseline, hud.panel.bottom());
      EXPECT_GT(item.baseline, hud.panel.y);
    }
  }
}

TEST(HudLayout, StripLaysRobotsOutInColumns) {
  const TextPainter text;
  const FrameLayout l = frameLayout(800, 480, 22.5, 12.5);
  SceneHud hud;
  hud.title = "narrow_crossing";
  hud.time = "t = 1.0 s";
  hud.robots = robots(40);
  hud.panel = l.panel;
  const HudLayout layout = layoutHud(hud, 480, text);
  std::vector<int> columns;
  for (const HudItem& item : layout.items)
    if (item.kind == HudItem::Kind::Robot &&
        std::find(columns.begin(), columns.end(), item.swatch.x) == columns.end())
      columns.push_back(item.swatch.x);
  EXPECT_GE(columns.size(), 3u);
  EXPECT_EQ(layout.listed + layout.more, 40);
  EXPECT_GT(layout.more, 0);
  for (const HudItem& item : layout.items) {
    EXPECT_LT(item.baseline, hud.panel.bottom());
    EXPECT_GT(item.baseline - item.size, hud.panel.y);
  }
}

TEST(HudLayout, SummaryCountsStatesInAFixedOrder) {
  std::vector<HudRobot> list = robots(6);
  list[1].state = "halted";
  list[3].state = "arrived";
  list[4].state = "halted";
  list[5].state = "waiting";
  EXPECT_EQ(hudSummary(list, 1), "+ 5 more: 1 moving, 2 halted, 1 arrived, 1 waiting");
  EXPECT_EQ(hudSummary(list, 6), "+ 0 more");
}

TEST(HudLayout, LongNamesAreElidedNotClipped) {
  const TextPainter text;
  const std::string name = "Maximiliane-Alexandra von Hohenzollern-Sigmaringen";
  const std::string shortName = elide(name, 120, 16, text);
  EXPECT_TRUE(endsWith(shortName, kEllipsis));
  EXPECT_LE(text.measure(shortName, 16), 120);
  EXPECT_GT(text.measure(shortName, 16), 90);  // as much as fits, not just "…"
  EXPECT_EQ(name.compare(0, shortName.size() - kEllipsis.size(),
                         shortName.substr(0, shortName.size() - kEllipsis.size())),
            0);
  EXPECT_EQ(elide("Jay", 120, 16, text), "Jay");
  EXPECT_EQ(elide(name, 2, 16, text), "");
  // whole characters go: no half of a two-byte letter before the ellipsis
  const std::string polish =
      "\xC5\x81ukasz \xC5\xBB\xC3\xB3\xC5\x82kiewski-Brz\xC4\x99"
      "czyszczykiewicz";
  for (int width = 20; width < 200; width += 7) {
    const std::string e = elide(polish, width, 14, text);
    ASSERT_TRUE(endsWith(e, kEllipsis)) << width;
    const std::string kept = e.substr(0, e.size() - kEllipsis.size());
    EXPECT_EQ(polish.compare(0, kept.size(), kept), 0);
    if (kept.size() < polish.size()) {
      EXPECT_NE(static_cast<unsigned char>(polish[kept.size()]) & 0xC0, 0x80) << width;
    }
  }
  // in the panel: the name is shortened, its state kept
  std::vector<HudRobot> list = robots(2);
  list[0].name = name;
  const HudLayout layout = layoutHud(sideHud(600, 600, list), 600, text);
  for (const HudItem& item : layout.items)
    if (item.kind == HudItem::Kind::Robot && item.robot == 0) {
      // elided in the middle: its start and its end kept
      EXPECT_NE(item.text.find(kEllipsis), std::string::npos) << item.text;
      EXPECT_TRUE(endsWith(item.text, "en: moving")) << item.text;
      EXPECT_EQ(item.text.rfind("Ma", 0), 0u) << item.text;
    }
}

TEST(HudLayout, NamesKeepTheirEndsWhereTeamsDiffer) {
  const TextPainter text;
  const std::string a = elideName("robot_with_a_long_name_17", 100, 14, text);
  const std::string b = elideName("robot_with_a_long_name_18", 100, 14, text);
  EXPECT_NE(a, b);
  EXPECT_TRUE(endsWith(a, "17")) << a;
  EXPECT_EQ(a.rfind("rob", 0), 0u) << a;
  EXPECT_NE(a.find(kEllipsis), std::string::npos) << a;
  EXPECT_LE(text.measure(a, 14), 100);
  EXPECT_GT(text.measure(a, 14), 70);  // as much as fits
  EXPECT_EQ(elideName("Jay", 100, 14, text), "Jay");
  EXPECT_EQ(elideName("robot_with_a_long_name_17", 2, 14, text), "");
  // whole UTF-8 characters on both sides of the ellipsis
  const std::string polish =
      "\xC5\x81ukasz \xC5\xBB\xC3\xB3\xC5\x82kiewski-Brz\xC4\x99"
      "czyszczykiewicz \xC5\x81\xC3\xB3"
      "d\xC5\xBA";
  for (int width = 20; width < 200; width += 7) {
    const std::string e = elideName(polish, width, 14, text);
    const std::size_t at = e.find(kEllipsis);
    ASSERT_NE(at, std::string::npos) << width;
    const std::string head = e.substr(0, at);
    const std::string tail = e.substr(at + kEllipsis.size());
    EXPECT_EQ(polish.compare(0, head.size(), head), 0) << width;
    EXPECT_TRUE(endsWith(polish, tail)) << width;
    if (!tail.empty()) {
      EXPECT_NE(static_cast<unsigned char>(tail[0]) & 0xC0, 0x80) << width;
    }
    EXPECT_LE(text.measure(e, 14), width);
  }
}

TEST(HudLayout, LabelsSitBesideRobotsAndNeverCoverRobotsOrGoals) {
  const TextPainter text;
  SceneHud hud = sideHud(400, 400, robots(4));
  hud.labels = true;
  // robots in the map view; robot 1 has its goal right of it, robot 3 is boxed in
  hud.robots[0].footprint = {40, 40, 12, 12};
  hud.robots[1].footprint = {100, 100, 12, 12};
  hud.robots[2].footprint = {200, 300, 12, 12};
  hud.robots[3].footprint = {150, 200, 12, 12};
  for (const HudRobot& r : hud.robots) hud.keepClear.push_back(r.footprint);
  hud.keepClear.push_back({114, 90, 30, 30});                            // robot 1's goal
  for (const PixelRect& r : std::vector<PixelRect>{{100, 170, 110, 28},  // around robot 3
                                                   {100, 214, 110, 40},
                                                   {100, 198, 48, 16},
                                                   {164, 198, 48, 16}})
    hud.keepClear.push_back(r);
  const std::vector<HudLabel> labels = placeLabels(hud, 400, text);
  ASSERT_EQ(labels.size(), 3u);
  for (const HudLabel& l : labels) {
    EXPECT_NE(l.robot, 3);
    EXPECT_EQ(l.text, hud.robots[std::size_t(l.robot)].name);
    EXPECT_TRUE(hud.mapView.encloses(l.box));
    for (const PixelRect& k : hud.keepClear) EXPECT_FALSE(k.intersects(l.box));
    // beside its robot: within a label height of the footprint
    const PixelRect& f = hud.robots[std::size_t(l.robot)].footprint;
    EXPECT_LT(std::max({f.x - l.box.right(), l.box.x - f.right(), f.y - l.box.bottom(),
                        l.box.y - f.bottom()}),
              l.box.height);
  }
  // robot 1's label moved off its goal (to the left)
  EXPECT_LT(labels[1].box.right(), hud.robots[1].footprint.x + 1);
  hud.labels = false;
  EXPECT_TRUE(placeLabels(hud, 400, text).empty());
}

TEST(HudLayout, NonLatinNamesUseDejaVuGlyphs) {
  const TextPainter text;
  EXPECT_TRUE(text.covers("J\xC3\xBCrgen"));                             // Jürgen
  EXPECT_TRUE(text.covers("\xC5\x81ukasz"));                             // Łukasz
  EXPECT_TRUE(text.covers("\xCE\x95\xCE\xBB\xCE\xAD\xCE\xBD\xCE\xB7"));  // Ελένη
  EXPECT_TRUE(text.covers("\xD0\x94\xD0\xBC\xD0\xB8\xD1\x82\xD1\x80\xD0\xB8\xD0\xB9"));  // Дмитрий
  EXPECT_FALSE(text.covers("\xE6\x9C\xBA\xE5\x99\xA8\xE4\xBA\xBA"));  // 机器人
  // Ł is its own glyph: different from L and wider than nothing
  Image a = Image::filled(60, 40, 255, 255, 255);
  Image b = a;
  text.draw(a, "\xC5\x81", 10, 30, 24, {0, 0, 0, 1});
  text.draw(b, "L", 10, 30, 24, {0, 0, 0, 1});
  EXPECT_NE(a.rgba, b.rgba);
}

TEST(HudLayout, MissingGlyphIsABoxReportedOnce) {
  const TextPainter text;
  ::testing::internal::CaptureStderr();
  Image image = Image::filled(60, 40, 255, 255, 255);
  text.draw(image, "\xE4\xBA\xBA", 10, 30, 28, {0, 0, 0, 1});  // 人 (U+4EBA), not in DejaVu
  Image again = Image::filled(60, 40, 255, 255, 255);
  text.draw(again, "\xE4\xBA\xBA", 10, 30, 28, {0, 0, 0, 1});
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("U+4EBA"), err.rfind("U+4EBA"));
  ASSERT_NE(err.find("U+4EBA"), std::string::npos);
  EXPECT_EQ(image.rgba, again.rgba);
  // a hollow box: the changed pixels form a rectangle's border, its inside stays white
  int x0 = 60, y0 = 40, x1 = -1, y1 = -1;
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 60; ++x)
      if (image.at(x, y)[0] != 255) {
        x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      }
  ASSERT_GT(x1 - x0, 8);
  ASSERT_GT(y1 - y0, 12);
  EXPECT_EQ(y1, 29);  // standing on the baseline
  for (int x = x0; x <= x1; ++x) EXPECT_EQ(image.at(x, y0)[0], 0);
  for (int y = y0; y <= y1; ++y) EXPECT_EQ(image.at(x0, y)[0], 0);
  EXPECT_EQ(image.at((x0 + x1) / 2, (y0 + y1) / 2)[0], 255);
}

}  // namespace
}  // namespace fleet
