// The render section's frame keys: old_path_color, paths, labels (defaults, values, errors).

#include <gtest/gtest.h>

#include <string>

#include "fleet/world/world_loader.hpp"
#include "support/world_text.hpp"

namespace fleet {
namespace {

using testing::errorOf;
using testing::kTwoRobots;

TEST(RenderKeys, Defaults) {
  const WorldSpec w = parseWorld(kTwoRobots, "inline.yaml");
  EXPECT_FALSE(w.render.oldPathColor.has_value());
  EXPECT_EQ(w.render.paths, "first_and_current");
  EXPECT_EQ(w.render.labels, "auto");
}

TEST(RenderKeys, Values) {
  const WorldSpec w = parseWorld(
      kTwoRobots + "render: {old_path_color: green, paths: all, labels: false}\n", "inline.yaml");
  ASSERT_TRUE(w.render.oldPathColor.has_value());
  EXPECT_EQ(w.render.oldPathColor->r, 22);
  EXPECT_EQ(w.render.oldPathColor->g, 163);
  EXPECT_EQ(w.render.oldPathColor->b, 74);
  EXPECT_EQ(w.render.paths, "all");
  EXPECT_EQ(w.render.labels, "false");
  const WorldSpec hex = parseWorld(
      kTwoRobots + "render: {old_path_color: \"#102030\", paths: current, labels: True}\n",
      "inline.yaml");
  EXPECT_EQ(hex.render.oldPathColor->b, 0x30);
  EXPECT_EQ(hex.render.paths, "current");
  EXPECT_EQ(hex.render.labels, "true");
  EXPECT_EQ(parseWorld(kTwoRobots + "render: {labels: auto}\n", "inline.yaml").render.labels,
            "auto");
}

TEST(RenderKeys, SingleDynamicDrawsTheOldPathGreen) {
  const WorldSpec w = loadWorld(FLEET_SOURCE_DIR "/worlds/single_dynamic.yaml");
  ASSERT_TRUE(w.render.oldPathColor.has_value());
  EXPECT_EQ(w.render.oldPathColor->g, 163);
  EXPECT_EQ(w.render.paths, "first_and_current");
}

TEST(RenderKeys, BadValuesAreLocated) {
  EXPECT_EQ(errorOf(kTwoRobots + "render: {paths: alll}\n"),
            "inline.yaml:5:17: render.paths: unknown paths \"alll\" (did you mean \"all\"?); "
            "expected \"first_and_current\", \"all\" or \"current\"");
  EXPECT_EQ(errorOf(kTwoRobots + "render: {labels: maybe}\n"),
            "inline.yaml:5:18: render.labels: expected auto, true or false, found \"maybe\"");
  EXPECT_EQ(errorOf(kTwoRobots + "render: {labels: \"true\"}\n"),
            "inline.yaml:5:18: render.labels: expected true or false, found the string \"true\"");
  const std::string color = errorOf(kTwoRobots + "render: {old_path_color: greem}\n");
  EXPECT_EQ(color.rfind("inline.yaml:5:26: render.old_path_color: ", 0), 0u) << color;
  EXPECT_NE(color.find("greem"), std::string::npos) << color;
}

}  // namespace
}  // namespace fleet
