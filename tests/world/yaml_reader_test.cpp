// The world loader's typed YAML reads (src/world/yaml_reader.hpp): each accepts exactly its
// spelling and rejects the rest as `file:line:col: field: message`, located at the value (or,
// for a null value, at its key), with the field path of the nesting.

#include "world/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "support/thrown_error.hpp"

namespace fleet {
namespace {

using testing::thrownError;

// the top-level map of `yaml`, read as "f.yaml" with any keys allowed
MapReader yamlTop(const std::string& yaml) {
  const YAML::Node root = loadSingleDocument(yaml, "f.yaml");
  return MapReader(FieldNode(root, "f.yaml", "", root.Mark()));
}

// the value of key `k` in the one-line document `k: <value>`
FieldNode yamlValue(const std::string& value) {
  return yamlTop("k: " + value + "\n").required("k");
}

// the error of reading `k: <value>` with `read`
template <class Read>
std::string yamlValueError(const std::string& value, Read read) {
  return thrownError([&] { read(yamlValue(value)); });
}

TEST(YamlReader, ASingleDocumentLoadsAndTrailingEmptyDocumentsAreIgnored) {
  EXPECT_EQ(loadSingleDocument("a: 1\n", "f.yaml")["a"].as<int>(), 1);
  EXPECT_EQ(loadSingleDocument("a: 1\n---\n", "f.yaml")["a"].as<int>(), 1);
  EXPECT_EQ(loadSingleDocument("---\na: 2\n...\n", "f.yaml")["a"].as<int>(), 2);
}

TEST(YamlReader, EmptyFilesSecondDocumentsAndSyntaxErrorsAreLocated) {
  EXPECT_EQ(thrownError([] { loadSingleDocument("", "f.yaml"); }),
            "f.yaml:1:1: world file is empty");
  EXPECT_EQ(thrownError([] { loadSingleDocument("# only a comment\n", "f.yaml"); }),
            "f.yaml:1:1: world file is empty");
  EXPECT_EQ(thrownError([] { loadSingleDocument("a: 1\n---\nb: 2\n", "f.yaml"); }),
            "f.yaml:3:1: expected a single YAML document, found another one here (remove the "
            "`---`)");
  const std::string syntax = thrownError([] { loadSingleDocument("a: [1, 2\nb: 3\n", "f.yaml"); });
  EXPECT_EQ(syntax.rfind("f.yaml:", 0), 0u) << syntax;
  EXPECT_NE(syntax.find(": YAML syntax error: "), std::string::npos) << syntax;
}

TEST(YamlReader, InputThatMakesYamlCppRepeatAnEmptyDocumentIsAnErrorNotAHang) {
  // yaml-cpp 0.7 yields empty documents forever at a leading `,` (jbeder/yaml-cpp#1040)
  const std::string e = thrownError([] { loadSingleDocument(",", "f.yaml"); });
  EXPECT_EQ(e.rfind("f.yaml:1:", 0), 0u) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(YamlReader, LocationsArePlusOneOfTheMarkAndZeroWhenUnknown) {
  YAML::Mark mark;
  mark.line = 4;
  mark.column = 9;
  const SourceLocation at = toLocation("w.yaml", mark);
  EXPECT_EQ(at.file, "w.yaml");
  EXPECT_EQ(at.line, 5);
  EXPECT_EQ(at.column, 10);
  const SourceLocation unknown = toLocation("w.yaml", YAML::Mark::null_mark());
  EXPECT_EQ(unknown.line, 0);
  EXPECT_EQ(unknown.column, 0);
  EXPECT_EQ(thrownError([&] { failAt("w.yaml", mark, "bad"); }), "w.yaml:5:10: bad");
}

TEST(YamlReader, NumbersInMessagesAndRangesInWords) {
  EXPECT_EQ(formatNumber(3.0), "3");
  EXPECT_EQ(formatNumber(-2.0), "-2");
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(1.0 / 3.0), "0.3333333333");
  EXPECT_EQ(formatNumber(1e15), "1e+15");  // too large to print as an integer
  EXPECT_EQ(NumberRange::positive(1000).describe(), "> 0 and <= 1000");
  EXPECT_EQ(NumberRange::nonNegative(2.5).describe(), ">= 0 and <= 2.5");
  EXPECT_EQ(childPath("", "grid"), "grid");
  EXPECT_EQ(childPath("robots[1]", "goal"), "robots[1].goal");
}

TEST(YamlReader, NumbersAcceptTheCoreSchemaSpellingsInRange) {
  const NumberRange r = NumberRange::nonNegative(1000);
  EXPECT_DOUBLE_EQ(yamlValue("1.5").asNumber(r), 1.5);
  EXPECT_DOUBLE_EQ(yamlValue("1e3").asNumber(r), 1000.0);
  EXPECT_DOUBLE_EQ(yamlValue(".5").asNumber(r), 0.5);
  EXPECT_DOUBLE_EQ(yamlValue("+2").asNumber(r), 2.0);
  EXPECT_DOUBLE_EQ(yamlValue("0").asNumber(r), 0.0);  // [0, ...]: 0 allowed
  auto positive = [](const FieldNode& f) { f.asNumber(NumberRange::positive(10)); };
  EXPECT_EQ(yamlValueError("0", positive),
            "f.yaml:1:4: k: must be a finite number > 0 and <= 10, found 0");
  EXPECT_EQ(yamlValueError("10.5", positive),
            "f.yaml:1:4: k: must be a finite number > 0 and <= 10, found 10.5");
  EXPECT_EQ(yamlValueError(".inf", positive),
            "f.yaml:1:4: k: must be a finite number > 0 and <= 10, found .inf");
  EXPECT_EQ(yamlValueError("1e999", positive),
            "f.yaml:1:4: k: must be a finite number > 0 and <= 10, found 1e999");
  EXPECT_EQ(yamlValueError("'3'", positive),
            "f.yaml:1:4: k: expected a number, found the string \"3\"");
  EXPECT_EQ(yamlValueError("0x10", positive), "f.yaml:1:4: k: expected a number, found \"0x10\"");
  EXPECT_EQ(yamlValueError("++1", positive), "f.yaml:1:4: k: expected a number, found \"++1\"");
  EXPECT_EQ(yamlValueError("[1]", positive),
            "f.yaml:1:4: k: expected a number, found a list of 1 value");
  // a null value is reported at its key
  EXPECT_EQ(yamlValueError("", positive), "f.yaml:1:1: k: expected a number, found nothing (null)");
}

TEST(YamlReader, IntegersHaveNoFractionAndStayInTheirBounds) {
  EXPECT_EQ(yamlValue("7").asInt(0, 10), 7);
  EXPECT_EQ(yamlValue("-3").asInt(-5, 5), -3);
  auto small = [](const FieldNode& f) { f.asInt(0, 10); };
  EXPECT_EQ(yamlValueError("7.0", small), "f.yaml:1:4: k: expected an integer, found 7.0");
  EXPECT_EQ(yamlValueError("1e2", small), "f.yaml:1:4: k: expected an integer, found 1e2");
  EXPECT_EQ(yamlValueError("11", small), "f.yaml:1:4: k: must be an integer in 0..10, found 11");
  EXPECT_EQ(yamlValueError("-1", small), "f.yaml:1:4: k: must be an integer in 0..10, found -1");
  // beyond long long: still out of range, not wrapped around into it
  EXPECT_EQ(yamlValueError("99999999999999999999", small),
            "f.yaml:1:4: k: must be an integer in 0..10, found 99999999999999999999");
  EXPECT_EQ(yamlValueError("seven", small), "f.yaml:1:4: k: expected an integer, found \"seven\"");
  EXPECT_EQ(yamlValueError("\"7\"", small),
            "f.yaml:1:4: k: expected an integer, found the string \"7\"");
}

TEST(YamlReader, BooleansAreTheCoreSchemaSixUnquoted) {
  for (const char* t : {"true", "True", "TRUE"}) EXPECT_TRUE(yamlValue(t).asBool()) << t;
  for (const char* f : {"false", "False", "FALSE"}) EXPECT_FALSE(yamlValue(f).asBool()) << f;
  auto read = [](const FieldNode& f) { f.asBool(); };
  EXPECT_EQ(yamlValueError("yes", read), "f.yaml:1:4: k: expected true or false, found \"yes\"");
  EXPECT_EQ(yamlValueError("1", read), "f.yaml:1:4: k: expected true or false, found 1");
  EXPECT_EQ(yamlValueError("'true'", read),
            "f.yaml:1:4: k: expected true or false, found the string \"true\"");
}

TEST(YamlReader, StringsAreScalarsOfValidUtf8) {
  EXPECT_EQ(yamlValue("hello world").asString(), "hello world");
  EXPECT_EQ(yamlValue("'42'").asString(), "42");
  auto read = [](const FieldNode& f) { f.asString(); };
  EXPECT_EQ(yamlValueError("{a: 1}", read), "f.yaml:1:4: k: expected a string, found a map");
  EXPECT_EQ(yamlValueError("[a, b]", read),
            "f.yaml:1:4: k: expected a string, found a list of 2 values");
  EXPECT_EQ(yamlValueError(std::string("ab\xff"), read),
            "f.yaml:1:4: k: is not valid UTF-8 (byte 3 of the string)");
}

TEST(YamlReader, CellsAndRectsReportABadElementAtItsPositionUnderTheFieldsPath) {
  const Cell c = yamlValue("[3, -4]").asCell();
  EXPECT_EQ(c, (Cell{3, -4}));
  EXPECT_EQ(yamlValue("[0, 1, 2, 3]").asIntegers({"x0", "y0", "x1", "y1"}, "a rect"),
            (std::vector<int>{0, 1, 2, 3}));
  auto cell = [](const FieldNode& f) { f.asCell(); };
  EXPECT_EQ(yamlValueError("[3]", cell),
            "f.yaml:1:4: k: expected a cell [x, y] of two integers, found a list of 1 value");
  EXPECT_EQ(yamlValueError("5", cell),
            "f.yaml:1:4: k: expected a cell [x, y] of two integers, found 5");
  EXPECT_EQ(yamlValueError("[3, y]", cell), "f.yaml:1:8: k: y must be an integer, found \"y\"");
  EXPECT_EQ(yamlValueError("[3.5, 1]", cell), "f.yaml:1:5: k: x must be an integer, found 3.5");
  EXPECT_EQ(yamlValueError("[3, 2000000000]", cell),
            "f.yaml:1:8: k: y = 2000000000 is out of range");
  EXPECT_EQ(yamlValue("[-1000000000, 1000000000]").asCell(), (Cell{-1000000000, 1000000000}));
}

TEST(YamlReader, ColoursAreNamesOrHexWithHintsForCommonMistakes) {
  const Rgb red = yamlValue("red").asColor();
  EXPECT_EQ(red.r, 220);
  EXPECT_EQ(red.g, 38);
  EXPECT_EQ(red.b, 38);
  const Rgb hex = yamlValue("\"#0a0B0c\"").asColor();
  EXPECT_EQ(hex.r, 10);
  EXPECT_EQ(hex.g, 11);
  EXPECT_EQ(hex.b, 12);
  auto read = [](const FieldNode& f) { f.asColor(); };
  // unquoted, `#` starts a comment: the value is null
  EXPECT_EQ(yamlValueError("#ff0000", read),
            "f.yaml:1:1: k: expected a colour name or \"#rrggbb\", found nothing (null) (quote hex "
            "colours: \"#ff0000\", since # starts a YAML comment)");
  EXPECT_EQ(yamlValueError("\"#ff00\"", read),
            "f.yaml:1:4: k: expected \"#rrggbb\" with 6 hex digits, found \"#ff00\"");
  const std::string typo = yamlValueError("Rde", read);
  EXPECT_EQ(typo.rfind("f.yaml:1:4: k: unknown colour \"Rde\" (did you mean \"red\"?); expected "
                       "one of red, green, ",
                       0),
            0u)
      << typo;
  EXPECT_NE(typo.find(", white, or \"#rrggbb\""), std::string::npos) << typo;
}

TEST(YamlReader, ItemsOfAListCarryTheirIndexInThePath) {
  const FieldNode list = yamlValue("[a, b, c]");
  EXPECT_TRUE(list.isSequence());
  EXPECT_EQ(list.expectSequence(), 3u);
  EXPECT_EQ(list.item(2).path(), "k[2]");
  EXPECT_EQ(list.item(2).asString(), "c");
  EXPECT_EQ(list.item(1).location().column, 8);
  EXPECT_EQ(yamlValueError("a", [](const FieldNode& f) { f.expectSequence("a list of robots"); }),
            "f.yaml:1:4: k: expected a list of robots, found \"a\"");
}

TEST(YamlReader, AMapAllowsOnlyItsKeysEachOnce) {
  const std::string doc = "grid: {width: 3, height: 2}\nname: w\n";
  const MapReader top = yamlTop(doc);
  EXPECT_EQ(top.keys(), (std::vector<std::string>{"grid", "name"}));
  const MapReader grid(top.required("grid"), {"width", "height"});
  EXPECT_EQ(grid.integer("width", 0, 1, 10), 3);
  EXPECT_EQ(grid.integer("depth", 7, 1, 10), 7);  // absent: the fallback
  EXPECT_DOUBLE_EQ(grid.number("height", 0.0, NumberRange::positive(5)), 2.0);
  EXPECT_TRUE(grid.boolean("wrap", true));
  EXPECT_EQ(grid.color("tint", Rgb{1, 2, 3}).g, 2);
  EXPECT_FALSE(grid.has("depth"));
  EXPECT_EQ(grid.find("width")->path(), "grid.width");
  EXPECT_EQ(grid.keyField("height").location().column, 18);  // the key, not its value
  EXPECT_EQ(thrownError([&] {
              MapReader(top.required("grid"), {"width", "heigth"});
            }),
            "f.yaml:1:18: grid: unknown key \"height\" (did you mean \"heigth\"?)");
  EXPECT_EQ(thrownError([&] {
              MapReader(top.required("grid"), {"width", "cells"});
            }),
            "f.yaml:1:18: grid: unknown key \"height\"; valid keys: width, cells");
  EXPECT_EQ(thrownError([&] { grid.required("depth"); }),
            "f.yaml:1:7: grid: missing required key \"depth\"");
  EXPECT_EQ(thrownError([&] { top.required("robots"); }),
            "f.yaml:1:1: missing required key \"robots\"");
}

TEST(YamlReader, DuplicateKeysNameTheFirstLineAndNonMapsAreRefused) {
  EXPECT_EQ(thrownError([] { yamlTop("a: 1\nb: 2\na: 3\n"); }),
            "f.yaml:3:1: duplicate key \"a\" (first given at line 1)");
  EXPECT_EQ(thrownError([] { yamlTop("- 1\n- 2\n"); }),
            "f.yaml:1:1: expected a map, found a list of 2 values");
  EXPECT_EQ(thrownError([] { yamlTop("[1, 2]: x\n"); }),
            "f.yaml:1:1: expected a key name, found a list of 2 values");
}

}  // namespace
}  // namespace fleet
