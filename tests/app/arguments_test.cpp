// Command-line values `X,Y` and `X0,Y0,X1,Y1` (src/app/arguments.cpp): exact counts of
// integers, corners put in order, and errors that name the option and echo the text.

#include "app/arguments.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/thrown_error.hpp"

namespace fleet {
namespace {

using testing::thrownError;

TEST(Arguments, IntegersAreReadInOrderWithSigns) {
  EXPECT_EQ(app::parseIntegers("3,-4,0,7", 4, "--rect", "A,B,C,D"),
            (std::vector<int>{3, -4, 0, 7}));
  EXPECT_EQ(app::parseIntegers("2147483647", 1, "--n", "N"), (std::vector<int>{2147483647}));
}

TEST(Arguments, ACellIsXThenY) {
  const Cell c = app::parseCellArgument("12,5", "--start");
  EXPECT_EQ(c.x, 12);
  EXPECT_EQ(c.y, 5);
}

TEST(Arguments, ARectangleHasItsCornersInOrderWhicheverWayItIsGiven) {
  for (const char* text : {"1,2,8,9", "8,9,1,2", "8,2,1,9", "1,9,8,2"}) {
    const auto [lo, hi] = app::parseRectArgument(text, "--block");
    EXPECT_EQ(lo.x, 1) << text;
    EXPECT_EQ(lo.y, 2) << text;
    EXPECT_EQ(hi.x, 8) << text;
    EXPECT_EQ(hi.y, 9) << text;
  }
  const auto [lo, hi] = app::parseRectArgument("4,4,4,4", "--block");  // one cell
  EXPECT_EQ(lo.x, hi.x);
  EXPECT_EQ(lo.y, hi.y);
}

TEST(Arguments, MalformedValuesNameTheOptionTheShapeAndTheText) {
  // every malformed spelling: not an integer, empty parts, spaces, overflow, a fraction
  for (const char* text : {"1,x", "1,", ",1", "", "1 ,2", " 1,2", "1,2 ", "1.5,2", "1;2",
                           "99999999999,1", "++1,2", "+-1,2", "+,2", "0x1,2"}) {
    EXPECT_EQ(thrownError([&] { app::parseCellArgument(text, "--start"); }),
              std::string("fleet: --start: expected X,Y (integers), got \"") + text + "\"")
        << text;
  }
}

TEST(Arguments, ASignedIntegerMayCarryALeadingPlus) {
  const Cell c = app::parseCellArgument("+3,-4", "--start");
  EXPECT_EQ(c.x, 3);
  EXPECT_EQ(c.y, -4);
  EXPECT_EQ(app::parseCellArgument("3,+4", "--start").y, 4);
}

TEST(Arguments, TheWrongNumberOfIntegersSaysHowManyAreExpected) {
  EXPECT_EQ(thrownError([] { app::parseCellArgument("1,2,3", "--goal"); }),
            "fleet: --goal: expected X,Y (2 integers), got \"1,2,3\"");
  EXPECT_EQ(thrownError([] { app::parseCellArgument("7", "--goal"); }),
            "fleet: --goal: expected X,Y (2 integers), got \"7\"");
  EXPECT_EQ(thrownError([] { app::parseRectArgument("1,2,3", "--block"); }),
            "fleet: --block: expected X0,Y0,X1,Y1 (4 integers), got \"1,2,3\"");
}

TEST(Arguments, AnArgumentErrorHasNoFilePositionButTheOption) {
  try {
    app::argumentError("--jobs", "must be at least 1");
    FAIL() << "argumentError returned";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostic().where.file, "fleet");
    EXPECT_EQ(e.diagnostic().where.line, 0);
    EXPECT_EQ(e.diagnostic().where.column, 0);
    EXPECT_EQ(e.diagnostic().field, "--jobs");
    EXPECT_STREQ(e.what(), "fleet: --jobs: must be at least 1");
  }
}

}  // namespace
}  // namespace fleet
